// Latent traversal: the cells' latents from the prior at the start state, one batched closed-loop
// rollout through the level's fixed interface, effects and their ranking.
#include "pyramid/latent_traversal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "engine/trajectory.hpp"
#include "humanoid/body_state.hpp"
#include "humanoid/hinge_layout.hpp"
#include "pyramid/latent_interface.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {
namespace {

constexpr int kBodies = 24;
constexpr double kFallHeight = 0.15;

struct Cells {
  std::vector<int> coordinate;  // per env
  std::vector<double> offset;   // per env, in prior standard deviations
};

// Body positions [steps][3 * kBodies x envs] of a rollout of the cells from the clip's start.
std::vector<std::vector<double>> roll_out(
    const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
    rl::HumanoidEnvConfig env_config, PyramidModel& pyramid, const TraversalConfig& config,
    const Cells& cells, int steps, std::vector<double>* prior_mean, std::vector<double>* prior_std,
    std::vector<double>* min_root, std::vector<uint8_t>* diverged, const std::optional<std::string>& recording) {
  const int envs = static_cast<int>(cells.coordinate.size());
  rl::TrackingTaskConfig task_config;
  task_config.seed = config.seed;
  task_config.free_run = true;
  task_config.fixed_clips.assign(static_cast<size_t>(envs), config.clip);
  env_config.num_envs = envs;
  env_config.max_episode_steps = steps + 1;
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  auto interface = std::make_shared<LatentInterface>(pyramid, config.level, envs, task->obs_dim(),
                                                     rl::PdActionMap::from_model(model));
  rl::HumanoidEnv env(model, env_config, task, interface);
  rl::VecEnvStep step = env.reset(config.seed);

  // the prior at the start state (every env starts there: env 0's row)
  LatentLevel& level = pyramid.level(config.level);
  const int proprio = level.spec().proprio_dim, latent = level.spec().latent_dim;
  std::vector<float> row(step.observations.begin(), step.observations.begin() + proprio);
  level.proprio_normalizer().normalize(row.data(), row.data(), 1);
  const float* heads = level.prior().infer(row.data(), 1);
  std::vector<float> mean(static_cast<size_t>(latent)), log_std(static_cast<size_t>(latent));
  split_gaussian_head(level.spec(), heads, 1, mean.data(), log_std.data());
  if (prior_mean) prior_mean->assign(mean.begin(), mean.end());
  if (prior_std) {
    prior_std->resize(static_cast<size_t>(latent));
    for (int k = 0; k < latent; ++k)
      (*prior_std)[static_cast<size_t>(k)] = std::exp(log_std[static_cast<size_t>(k)]);
  }
  // dz: v sigma_k on coordinate k (the interface adds the prior mean at each boundary)
  std::vector<float> dz(static_cast<size_t>(envs) * latent, 0.0f);
  for (int e = 0; e < envs; ++e) {
    const int k = cells.coordinate[static_cast<size_t>(e)];
    dz[static_cast<size_t>(e) * latent + k] = static_cast<float>(
        cells.offset[static_cast<size_t>(e)] * std::exp(log_std[static_cast<size_t>(k)]));
  }
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  humanoid::MotionFrameBatch frames;
  std::vector<std::vector<double>> positions;
  if (min_root) min_root->assign(static_cast<size_t>(envs), 1e9);
  if (diverged) diverged->assign(static_cast<size_t>(envs), 0);
  engine::TrajectoryRecorder recorder(model, envs, task_config.control_dt);
  if (recording) {
    std::string label = "z";
    label += std::to_string(config.level);
    label += " traversal";
    recorder.set_label(std::move(label));
    std::vector<std::string> labels;  // "z<k> <offset>σ": coordinate k moved by offset sigmas
    char text[48];
    for (int e = 0; e < envs; ++e) {
      std::snprintf(text, sizeof(text), "z%d %+.3g\u03c3", cells.coordinate[static_cast<size_t>(e)],
                    cells.offset[static_cast<size_t>(e)]);
      labels.push_back(text);
    }
    recorder.set_env_labels(labels);
    recorder.capture(env.state());
  }
  for (int t = 0; t < steps; ++t) {
    step = env.step(dz.data());
    // free run: nothing ends an episode but a flagged lane (or the cap, past the last step)
    if (diverged)
      for (int e = 0; e < envs; ++e)
        if (step.terminated[e] || step.truncated[e]) (*diverged)[static_cast<size_t>(e)] = 1;
    humanoid::body_state_from_engine(model, layout, env.state(), frames);
    std::vector<double> now(static_cast<size_t>(3 * kBodies) * envs);
    for (int c = 0; c < 3 * kBodies; ++c)
      for (int e = 0; e < envs; ++e)
        now[static_cast<size_t>(c) * envs + e] = frames.at(frames.body_position, c, e);
    if (min_root)
      for (int e = 0; e < envs; ++e)
        (*min_root)[static_cast<size_t>(e)] =
            std::min((*min_root)[static_cast<size_t>(e)], now[static_cast<size_t>(2) * envs + e]);
    positions.push_back(std::move(now));
    if (recording) recorder.capture(env.state());
  }
  if (recording) {
    recorder.write(*recording);
    std::fprintf(stderr, "probe traverse: trajectory %s (%d cells)\n", recording->c_str(), envs);
  }
  return positions;
}

}  // namespace

TraversalResult traverse_latents(const engine::Model& model,
                                 std::shared_ptr<const humanoid::MotionLibrary> motions,
                                 rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                 const TraversalConfig& config,
                                 const std::optional<std::string>& recording, int top) {
  if (config.level < 1 || config.level > pyramid.num_levels())
    throw std::invalid_argument("traverse_latents: level " + std::to_string(config.level) +
                                " of a pyramid with " + std::to_string(pyramid.num_levels()) +
                                " level(s)");
  if (config.clip < 0 || config.clip >= motions->clip_count())
    throw std::invalid_argument("traverse_latents: clip " + std::to_string(config.clip) + " of " +
                                std::to_string(motions->clip_count()));
  if (config.values < 2 || config.range <= 0.0)
    throw std::invalid_argument("traverse_latents: need >= 2 offsets and a positive range");
  const int latent = pyramid.level(config.level).spec().latent_dim;
  TraversalResult result;
  result.level = config.level;
  result.values = config.values;
  result.range = config.range;
  result.steps = config.steps > 0 ? config.steps : pyramid.level(config.level).spec().horizon;
  for (int j = 0; j < config.values; ++j)
    result.offsets.push_back(-config.range + 2.0 * config.range * j / (config.values - 1));
  // the v = 0 reference of each coordinate is its own cell (offset 0 added where the grid lacks it)
  std::vector<double> grid = result.offsets;
  const bool has_zero = std::any_of(grid.begin(), grid.end(), [](double v) { return v == 0.0; });
  if (!has_zero) grid.push_back(0.0);
  const int per = static_cast<int>(grid.size());
  Cells cells;
  for (int k = 0; k < latent; ++k)
    for (int j = 0; j < per; ++j) {
      cells.coordinate.push_back(k);
      cells.offset.push_back(grid[static_cast<size_t>(j)]);
    }
  std::vector<double> min_root;
  std::vector<uint8_t> diverged;
  const auto positions = roll_out(model, motions, env, pyramid, config, cells, result.steps,
                                  &result.prior_mean, &result.prior_std, &min_root, &diverged, std::nullopt);
  const int envs = static_cast<int>(cells.coordinate.size());
  result.effect_m.assign(static_cast<size_t>(latent), 0.0);
  for (int k = 0; k < latent; ++k) {
    const int base = k * per;
    int zero = base;
    for (int j = 0; j < per; ++j)
      if (grid[static_cast<size_t>(j)] == 0.0) zero = base + j;
    double sum = 0.0;
    int cells_moved = 0;
    for (int j = 0; j < per; ++j) {
      const int e = base + j;
      if (e == zero || diverged[static_cast<size_t>(e)] || diverged[static_cast<size_t>(zero)]) continue;
      double cell = 0.0;
      for (const auto& now : positions)
        for (int b = 0; b < kBodies; ++b) {
          double squared = 0.0;
          for (int a = 0; a < 3; ++a) {
            const double d = now[static_cast<size_t>(3 * b + a) * envs + e] -
                             now[static_cast<size_t>(3 * b + a) * envs + zero];
            squared += d * d;
          }
          cell += std::sqrt(squared);
        }
      sum += cell / (static_cast<double>(positions.size()) * kBodies);
      ++cells_moved;
    }
    result.effect_m[static_cast<size_t>(k)] = cells_moved ? sum / cells_moved : 0.0;
  }
  for (int e = 0; e < envs; ++e) {
    result.falls += min_root[static_cast<size_t>(e)] < kFallHeight;
    result.diverged += diverged[static_cast<size_t>(e)];
  }
  result.ranking.resize(static_cast<size_t>(latent));
  std::iota(result.ranking.begin(), result.ranking.end(), 0);
  std::stable_sort(result.ranking.begin(), result.ranking.end(), [&](int a, int b) {
    return result.effect_m[static_cast<size_t>(a)] > result.effect_m[static_cast<size_t>(b)];
  });
  double total = 0.0, squares = 0.0;
  for (const double e : result.effect_m) {
    total += e;
    squares += e * e;
  }
  result.participation_ratio = squares > 0.0 ? total * total / squares : 0.0;
  if (recording) {
    Cells shown;
    for (int i = 0; i < std::min(top, latent); ++i)
      for (const double v : result.offsets) {
        shown.coordinate.push_back(result.ranking[static_cast<size_t>(i)]);
        shown.offset.push_back(v);
      }
    roll_out(model, motions, env, pyramid, config, shown, result.steps, nullptr, nullptr, nullptr, nullptr,
             recording);
  }
  return result;
}

std::string traversal_json(const TraversalResult& r) {
  const auto list = [](const auto& values, const char* format) {
    std::string text = "[";
    char item[32];
    for (size_t i = 0; i < values.size(); ++i) {
      std::snprintf(item, sizeof(item), format, static_cast<double>(values[i]));
      if (i) text += ", ";
      text += item;
    }
    return text + "]";
  };
  char head[160];
  std::snprintf(
      head, sizeof(head),
      "{\"level\": %d, \"steps\": %d, \"range_sigma\": %.3f, \"participation_ratio\": %.3f, "
      "\"falls\": %d, \"diverged\": %d, ",
      r.level, r.steps, r.range, r.participation_ratio, r.falls, r.diverged);
  std::string json = head;
  json += "\"offsets\": " + list(r.offsets, "%.3f");
  json += ", \"effect_m\": " + list(r.effect_m, "%.5f");
  json += ", \"ranking\": " + list(r.ranking, "%.0f");
  json += ", \"prior_mean\": " + list(r.prior_mean, "%.5f");
  json += ", \"prior_std\": " + list(r.prior_std, "%.5f");
  return json + "}";
}

}  // namespace mpyr::pyramid
