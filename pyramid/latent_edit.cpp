// Edit locality: one batch tracking the clip at level l, env 0 unedited, the others edited once;
// the distance to env 0 after the edit and how long it takes to settle.
#include "pyramid/latent_edit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "nn/random.hpp"
#include "pyramid/motion_features.hpp"
#include "pyramid/probe_rollout.hpp"

namespace mpyr::pyramid {
namespace {

constexpr uint64_t kDirectionStream = 0xED17;

void check(const humanoid::MotionLibrary& motions, const PyramidModel& pyramid,
           const EditConfig& c, double control_dt) {
  const std::string who = "edit_locality: ";
  if (c.level < 1 || c.level > pyramid.num_levels())
    throw std::invalid_argument(who + "level " + std::to_string(c.level) + " of a pyramid with " +
                                std::to_string(pyramid.num_levels()) + " level(s)");
  if (c.clip < 0 || c.clip >= motions.clip_count())
    throw std::invalid_argument(who + "clip " + std::to_string(c.clip) + " of a library of " +
                                std::to_string(motions.clip_count()));
  const int horizon = pyramid.level(c.level).spec().horizon;
  if (c.edit_step < 0 || c.edit_step % horizon != 0)
    throw std::invalid_argument(who + "edit step " + std::to_string(c.edit_step) +
                                " is not a multiple of H_" + std::to_string(c.level) + " = " +
                                std::to_string(horizon));
  if (c.window < 1) throw std::invalid_argument(who + "window must be >= 1");
  if (c.directions < 1) throw std::invalid_argument(who + "directions must be >= 1");
  if (!(c.size >= 0.0) || !std::isfinite(c.size))
    throw std::invalid_argument(who + "size must be a finite number >= 0");
  if (!(c.tolerance > 0.0)) throw std::invalid_argument(who + "tolerance must be > 0");
  // Past its end a clip's reference holds its last frame, which a moving humanoid cannot track:
  // the unedited rollout itself would stop being the tracking controller.
  const double needed = (c.edit_step + c.window) * control_dt;
  if (motions.duration(c.clip) + 1e-9 < needed) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "clip %s lasts %.2f s, shorter than the edit step plus the window (%d steps, "
                  "%.2f s)",
                  motions.clip(c.clip).name.c_str(), motions.duration(c.clip),
                  c.edit_step + c.window, needed);
    throw std::invalid_argument(who + text);
  }
}

// Seeded unit directions [directions][latent].
std::vector<std::vector<double>> directions(int count, int latent, uint64_t seed) {
  std::vector<std::vector<double>> u(static_cast<size_t>(count));
  for (int d = 0; d < count; ++d) {
    nn::Random random(seed, nn::stream_key(kDirectionStream, static_cast<uint64_t>(d), 0));
    std::vector<double>& v = u[static_cast<size_t>(d)];
    double norm = 0.0;
    for (int k = 0; k < latent; ++k) {
      v.push_back(random.normal());
      norm += v.back() * v.back();
    }
    for (double& x : v) x /= std::sqrt(norm);
  }
  return u;
}

}  // namespace

EditResult edit_locality(const engine::Model& model,
                         std::shared_ptr<const humanoid::MotionLibrary> motions,
                         rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                         const EditConfig& config) {
  check(*motions, pyramid, config, env.control_dt());
  LatentLevel& level = pyramid.level(config.level);
  const int latent = level.spec().latent_dim, proprio = level.spec().proprio_dim;
  const int n = 1 + config.directions, steps = config.edit_step + config.window;
  ProbeRollout rollout(model, motions, std::move(env), pyramid, config.level, config.clip, n,
                       steps, config.seed);
  const auto u = directions(config.directions, latent, config.seed);
  EditResult result;
  result.level = config.level;
  result.horizon = rollout.horizon();
  result.edit_step = config.edit_step;
  result.window = config.window;
  result.clip = motions->clip(config.clip).name;

  std::vector<ClipQuery> queries;
  std::vector<int> deciding;
  std::vector<float> means, rows, mean(static_cast<size_t>(n) * latent), log_std(mean.size());
  // distance[d][i]: env d + 1 against env 0 after step edit_step + 1 + i
  std::vector<std::vector<double>> distance(static_cast<size_t>(config.directions));
  for (int t = 0; t < steps; ++t) {
    deciding.clear();
    queries.clear();
    for (int e = 0; e < n; ++e)
      if (rollout.boundary()[static_cast<size_t>(e)]) {
        deciding.push_back(e);
        queries.push_back({e, config.clip, rollout.episode_step(e), std::nullopt});
      }
    means.resize(queries.size() * latent);
    if (!queries.empty())
      rollout.encoder().encode(rollout.bodies(), rollout.observations(), rollout.obs_width(),
                               queries, means.data());
    if (t == config.edit_step) {  // the prior's sigma at every env's state, one batch
      rows.resize(static_cast<size_t>(n) * proprio);
      for (int e = 0; e < n; ++e)
        std::copy_n(rollout.observations() + static_cast<size_t>(e) * rollout.obs_width(),
                    proprio, rows.data() + static_cast<size_t>(e) * proprio);
      level.proprio_normalizer().normalize(rows.data(), rows.data(), n);
      split_gaussian_head(level.spec(), level.prior().infer(rows.data(), n), n, mean.data(),
                          log_std.data());
    }
    for (size_t i = 0; i < deciding.size(); ++i) {
      const int e = deciding[i];
      float* z = rollout.top_latents() + static_cast<size_t>(e) * latent;
      std::copy_n(means.data() + i * latent, latent, z);
      if (t != config.edit_step || e == 0) continue;
      const std::vector<double>& direction = u[static_cast<size_t>(e - 1)];
      for (int k = 0; k < latent; ++k)
        z[k] += static_cast<float>(
            config.size *
            std::exp(static_cast<double>(log_std[static_cast<size_t>(e) * latent + k])) *
            direction[static_cast<size_t>(k)]);
    }
    rollout.step();
    if (t < config.edit_step) continue;
    for (int d = 0; d < config.directions; ++d)
      distance[static_cast<size_t>(d)].push_back(
          mean_body_distance(rollout.bodies(), d + 1, rollout.bodies(), 0));
  }
  // Envs that diverged (the unedited one: all of them) are left out.
  std::vector<int> kept;
  for (int d = 0; d < config.directions; ++d) {
    if (rollout.diverged(0) || rollout.diverged(d + 1))
      ++result.diverged;
    else
      kept.push_back(d);
  }
  if (rollout.diverged(0)) result.diverged = n;
  result.decay_m.assign(static_cast<size_t>(config.window), 0.0);
  for (const int d : kept) {
    const std::vector<double>& curve = distance[static_cast<size_t>(d)];
    // the steps after the edit that differ: curve[i] < tolerance for every i >= settle
    int settle = config.window;
    while (settle > 0 && curve[static_cast<size_t>(settle - 1)] < config.tolerance) --settle;
    result.settled.push_back(settle < config.window);
    result.locality.push_back(settle);
    for (int i = 0; i < config.window; ++i)
      result.decay_m[static_cast<size_t>(i)] += curve[static_cast<size_t>(i)] / kept.size();
  }
  for (const double v : result.decay_m) result.peak_m = std::max(result.peak_m, v);
  for (const int l : result.locality) result.mean_locality += l;
  if (!result.locality.empty()) result.mean_locality /= static_cast<double>(result.locality.size());
  return result;
}

std::string edit_json(const EditResult& r) {
  char item[256];
  int settled = 0;
  for (const uint8_t s : r.settled) settled += s;
  std::snprintf(item, sizeof(item),
                "{\"level\": %d, \"horizon\": %d, \"clip\": \"%s\", \"edit_step\": %d, "
                "\"window\": %d, \"edits\": %zu, \"settled\": %d, \"diverged\": %d, "
                "\"mean_locality_steps\": %.3f, \"peak_m\": %.5f, \"locality_steps\": [",
                r.level, r.horizon, r.clip.c_str(), r.edit_step, r.window, r.locality.size(),
                settled, r.diverged, r.mean_locality, r.peak_m);
  std::string json = item;
  for (size_t i = 0; i < r.locality.size(); ++i) {
    if (i) json += ", ";
    json += std::to_string(r.locality[i]);
  }
  json += "], \"decay_m\": [";
  for (size_t i = 0; i < r.decay_m.size(); ++i) {
    std::snprintf(item, sizeof(item), "%s%.5f", i ? ", " : "", r.decay_m[i]);
    json += item;
  }
  return json + "]}";
}

}  // namespace mpyr::pyramid
