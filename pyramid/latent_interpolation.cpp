// Latent interpolation: both clips' encoder means at each boundary, mixed per env; features,
// distances and how they change with alpha.
#include "pyramid/latent_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "engine/trajectory.hpp"
#include "humanoid/clip_selection.hpp"
#include "pyramid/probe_rollout.hpp"
#include "pyramid/two_clip_scores.hpp"

namespace mpyr::pyramid {
namespace {

void check(const humanoid::MotionLibrary& motions, const PyramidModel& pyramid,
           const InterpolationConfig& config, std::vector<int>& clips) {
  const std::string who = "interpolate_latents: ";
  if (config.level < 1 || config.level > pyramid.num_levels())
    throw std::invalid_argument(who + "level " + std::to_string(config.level) +
                                " of a pyramid with " + std::to_string(pyramid.num_levels()) +
                                " level(s)");
  clips = humanoid::parse_clip_list(config.clips, motions, who + "clips", true);
  if (clips.size() != 2)
    throw std::invalid_argument(who + "clips '" + config.clips + "': two names A,B expected");
  if (config.alphas.empty()) throw std::invalid_argument(who + "no alphas");
  const auto text = [](double v) {
    char item[32];
    std::snprintf(item, sizeof(item), "%g", v);
    return std::string(item);
  };
  for (size_t i = 0; i < config.alphas.size(); ++i) {
    const double a = config.alphas[i];
    if (!(a >= 0.0 && a <= 1.0))
      throw std::invalid_argument(who + "alpha " + text(a) + " outside [0, 1]");
    if (i > 0 && !(a > config.alphas[i - 1]))
      throw std::invalid_argument(who + "alphas must increase (" + text(a) + " after " +
                                  text(config.alphas[i - 1]) + ")");
  }
  if (config.steps < 1) throw std::invalid_argument(who + "steps must be >= 1");
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return rank;
}

AlphaTrend trend(std::string name, const std::vector<double>& alphas,
                 const std::vector<double>& values) {
  AlphaTrend t;
  t.name = std::move(name);
  t.spearman = spearman_correlation(alphas, values);
  double total = 0.0;
  for (size_t i = 0; i + 1 < values.size(); ++i) {
    const double jump = std::fabs(values[i + 1] - values[i]);
    total += jump;
    if (jump > t.largest_jump) {
      t.largest_jump = jump;
      t.jump_from = alphas[i];
      t.jump_to = alphas[i + 1];
    }
  }
  t.jump_share = total > 0.0 ? t.largest_jump / total : 0.0;
  return t;
}

// printf's text of v, or null (JSON) where it is not finite.
std::string number(const char* format, double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

}  // namespace

double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return 0.0;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / n;
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx == 0.0 || syy == 0.0) return 0.0;
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

InterpolationResult interpolate_latents(const engine::Model& model,
                                        std::shared_ptr<const humanoid::MotionLibrary> motions,
                                        rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                        const InterpolationConfig& config,
                                        const std::optional<std::string>& recording) {
  std::vector<int> clips;
  check(*motions, pyramid, config, clips);
  const int a = clips[0], b = clips[1];
  const int n = static_cast<int>(config.alphas.size());
  const int latent = pyramid.level(config.level).spec().latent_dim;
  ProbeRollout rollout(model, motions, std::move(env), pyramid, config.level, a, n, config.steps,
                       config.seed);
  InterpolationResult result;
  result.level = config.level;
  result.horizon = rollout.horizon();
  result.steps = config.steps;
  result.clip_a = motions->clip(a).name;
  result.clip_b = motions->clip(b).name;

  // clip B's time-0 Pelvis onto each env's start (all of them clip A's reference state)
  TwoClipScores scores(a, b, anchors_onto_envs(rollout, b));
  result.anchor_yaw = scores.anchors_b()[0].yaw;

  engine::TrajectoryRecorder recorder(model, n, rollout.control_dt());
  if (recording) {
    recorder.set_env_labels(value_labels("alpha", config.alphas));
    std::string label = "z";  // (not "z" + to_string: GCC 12's -Wrestrict false positive)
    label += std::to_string(config.level);
    label += " interpolation " + result.clip_a + " -> " + result.clip_b;
    recorder.set_label(std::move(label));
    recorder.capture(rollout.state());
  }
  result.rollouts.resize(static_cast<size_t>(n));
  std::vector<float> means;
  for (int t = 0; t < config.steps; ++t) {
    // z_A and z_B of the envs at a boundary
    std::vector<int> deciding;
    for (int e = 0; e < n; ++e)
      if (rollout.boundary()[static_cast<size_t>(e)]) deciding.push_back(e);
    const size_t rows = deciding.size();
    scores.encode(rollout.encoder(), rollout, deciding, latent, means);
    for (size_t i = 0; i < rows; ++i) {
      const int e = deciding[i];
      const double alpha = config.alphas[static_cast<size_t>(e)];
      float* z = rollout.top_latents() + static_cast<size_t>(e) * latent;
      const float* za = means.data() + i * latent;
      const float* zb = means.data() + (rows + i) * latent;
      for (int k = 0; k < latent; ++k)
        z[k] = static_cast<float>((1.0 - alpha) * static_cast<double>(za[k]) +
                                  alpha * static_cast<double>(zb[k]));
    }
    rollout.step();
    if (recording) recorder.capture(rollout.state());
    scores.add(rollout, t + 1);
  }
  if (recording) {
    recorder.write(*recording);
    std::fprintf(stderr, "probe interpolate: trajectory %s (%d envs, env i = alpha i)\n",
                 recording->c_str(), n);
  }
  for (int e = 0; e < n; ++e) {
    AlphaRollout& r = result.rollouts[static_cast<size_t>(e)];
    r.alpha = config.alphas[static_cast<size_t>(e)];
    r.features = scores.features(e);
    r.distance_a = scores.distance_a(e);
    r.distance_b = scores.distance_b(e);
    r.diverged_at = scores.diverged_at(e);
    r.positions = scores.positions(e);
  }
  std::vector<double> alphas;
  for (const AlphaRollout& r : result.rollouts)
    if (!r.diverged()) alphas.push_back(r.alpha);
  result.trend_alphas = static_cast<int>(alphas.size());
  for (int f = 0; f <= kFeatureCount + 1; ++f) {
    std::vector<double> values;
    for (const AlphaRollout& r : result.rollouts)
      if (!r.diverged())
        values.push_back(f < kFeatureCount    ? feature_values(r.features)[static_cast<size_t>(f)]
                         : f == kFeatureCount ? r.distance_a
                                              : r.distance_b);
    const std::string name = f < kFeatureCount    ? kFeatureNames[static_cast<size_t>(f)]
                             : f == kFeatureCount ? "distance_a_m"
                                                  : "distance_b_m";
    result.trends.push_back(trend(name, alphas, values));
  }
  return result;
}

std::string interpolation_json(const InterpolationResult& r) {
  char item[256];
  std::snprintf(item, sizeof(item),
                "{\"level\": %d, \"horizon\": %d, \"steps\": %d, \"clip_a\": \"%s\", \"clip_b\": "
                "\"%s\", \"anchor_yaw_rad\": %.4f, \"trend_alphas\": %d, \"alphas\": [",
                r.level, r.horizon, r.steps, r.clip_a.c_str(), r.clip_b.c_str(), r.anchor_yaw,
                r.trend_alphas);
  std::string json = item;
  for (size_t i = 0; i < r.rollouts.size(); ++i) {
    const AlphaRollout& a = r.rollouts[i];
    const auto values = feature_values(a.features);
    std::snprintf(item, sizeof(item),
                  "%s{\"alpha\": %.4f, \"valid_steps\": %d, \"diverged_at\": %d", i ? ", " : "",
                  a.alpha, a.features.steps, a.diverged_at);
    json += item;
    for (int f = 0; f < kFeatureCount; ++f) {
      json += ", \"";
      json += kFeatureNames[static_cast<size_t>(f)];
      json += "\": " + number("%.5f", values[static_cast<size_t>(f)]);
    }
    json += ", \"min_root_height_m\": " + number("%.4f", a.features.min_root_height);
    json += ", \"fell\": ";
    json += a.features.fell() ? "true" : "false";
    json += ", \"distance_a_m\": " + number("%.5f", a.distance_a);
    json += ", \"distance_b_m\": " + number("%.5f", a.distance_b) + "}";
  }
  json += "], \"trends\": [";
  for (size_t i = 0; i < r.trends.size(); ++i) {
    const AlphaTrend& t = r.trends[i];
    std::snprintf(item, sizeof(item),
                  "%s{\"name\": \"%s\", \"spearman\": %.4f, \"largest_jump\": %.4g, "
                  "\"jump_between\": [%.4f, %.4f], \"jump_share\": %.4f}",
                  i ? ", " : "", t.name.c_str(), t.spearman, t.largest_jump, t.jump_from, t.jump_to,
                  t.jump_share);
    json += item;
  }
  return json + "]}";
}

}  // namespace mpyr::pyramid
