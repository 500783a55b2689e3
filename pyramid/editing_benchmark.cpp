// The editing benchmark: per level, the interpolation, transition, edit-locality and traversal
// rollouts and their summaries.
#include "pyramid/editing_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "humanoid/clip_selection.hpp"
#include "humanoid/reference_anchor.hpp"
#include "pyramid/latent_interpolation.hpp"
#include "pyramid/latent_traversal.hpp"
#include "pyramid/motion_features.hpp"
#include "pyramid/probe_rollout.hpp"

namespace mpyr::pyramid {
namespace {

constexpr double kUprightHeight = 0.15;  // m: the Pelvis of a transition that stays upright
using Values = std::array<double, kFeatureCount>;

int clip_index(const humanoid::MotionLibrary& motions, const std::string& name) {
  return humanoid::parse_clip_list(name, motions, "editing benchmark: clip", false).at(0);
}

Values step_values(const humanoid::MotionFrameBatch& bodies, int env) {
  MotionFeatureSums sums;
  sums.add(bodies, env);
  return feature_values(sums.mean());
}

Values window_mean(const std::vector<Values>& steps, size_t window) {
  Values mean{};
  for (size_t i = steps.size() - window; i < steps.size(); ++i)
    for (int f = 0; f < kFeatureCount; ++f) mean[static_cast<size_t>(f)] += steps[i][f] / window;
  return mean;
}

void add_interpolation(const engine::Model& model,
                       std::shared_ptr<const humanoid::MotionLibrary> motions,
                       const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                       const EditingBenchmarkConfig& config, LevelEditingScores& scores) {
  double spearman = 0.0, share = 0.0;
  for (const auto& [a, b] : config.interpolation_pairs) {
    InterpolationConfig c;
    c.level = scores.level;
    c.clips = a + "," + b;
    c.alphas = config.alphas;
    c.steps = config.interpolation_steps;
    c.seed = config.seed;
    const InterpolationResult r = interpolate_latents(model, motions, env, pyramid, c);
    ++scores.interpolation_pairs;
    std::vector<double> alphas;
    std::vector<Values> values;
    for (const AlphaRollout& rollout : r.rollouts) {
      if (rollout.diverged()) {
        ++scores.interpolation_diverged;
        continue;
      }
      alphas.push_back(rollout.alpha);
      values.push_back(feature_values(rollout.features));
    }
    if (r.rollouts.front().diverged() || r.rollouts.back().diverged()) continue;
    for (int f = 0; f < kFeatureCount; ++f) {
      const auto i = static_cast<size_t>(f);
      const double change = values.back()[i] - values.front()[i];
      if (std::fabs(change) < kFeatureTolerances[i]) continue;  // the pair does not separate it
      std::vector<double> feature;
      double total = 0.0, largest = 0.0;
      for (size_t k = 0; k < values.size(); ++k) {
        feature.push_back(values[k][i]);
        if (k == 0) continue;
        const double jump = std::fabs(values[k][i] - values[k - 1][i]);
        total += jump;
        largest = std::max(largest, jump);
      }
      spearman += (change > 0 ? 1.0 : -1.0) * spearman_correlation(alphas, feature);
      share += largest / total;
      ++scores.separating_features;
    }
  }
  const double n = scores.separating_features;
  scores.monotonicity = n ? spearman / n : std::numeric_limits<double>::quiet_NaN();
  scores.jump_share = n ? share / n : std::numeric_limits<double>::quiet_NaN();
}

// From clip a's start, env e tracks a, then targets[e] re-anchored where it switches: whether it
// stayed upright and the steps until its features matched (0: never).
void transitions_from(const engine::Model& model,
                      std::shared_ptr<const humanoid::MotionLibrary> motions,
                      const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                      const EditingBenchmarkConfig& config, int level, int a,
                      const std::vector<int>& targets, std::vector<uint8_t>& upright,
                      std::vector<int>& match_steps) {
  const int n = static_cast<int>(targets.size()), s = config.segment_steps;
  const int latent = pyramid.level(level).spec().latent_dim;
  const auto w = static_cast<size_t>(config.match_window);
  ProbeRollout rollout(model, motions, env, pyramid, level, a, n, 2 * s, config.seed);
  std::vector<humanoid::HorizontalAnchor> anchors(static_cast<size_t>(n));
  std::vector<double> min_root(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<std::vector<Values>> simulated(static_cast<size_t>(n)), reference(simulated);
  match_steps.assign(static_cast<size_t>(n), 0);
  std::vector<ClipQuery> queries;
  std::vector<float> means;
  humanoid::MotionFrameBatch frames;
  for (int t = 0; t < 2 * s; ++t) {
    if (t == s) {  // each target's time-0 Pelvis onto its env's
      queries.clear();
      for (int e = 0; e < n; ++e) queries.push_back({e, targets[static_cast<size_t>(e)], 0, {}});
      rollout.encoder().reference(queries, 0, frames);
      for (int e = 0; e < n; ++e)
        anchors[static_cast<size_t>(e)] = humanoid::anchor_onto(frames, e, rollout.bodies(), e);
    }
    queries.clear();
    for (int e = 0; e < n; ++e)
      if (rollout.boundary()[static_cast<size_t>(e)])
        queries.push_back(t < s ? ClipQuery{e, a, t, std::nullopt}
                                : ClipQuery{e, targets[static_cast<size_t>(e)], t - s,
                                            anchors[static_cast<size_t>(e)]});
    if (!queries.empty()) {
      means.resize(queries.size() * latent);
      rollout.encoder().encode(rollout.bodies(), rollout.observations(), rollout.obs_width(),
                               queries, means.data());
      for (size_t i = 0; i < queries.size(); ++i)
        std::copy_n(means.data() + i * latent, latent,
                    rollout.top_latents() + static_cast<size_t>(queries[i].env) * latent);
    }
    rollout.step();
    const humanoid::MotionFrameBatch& bodies = rollout.bodies();
    for (int e = 0; e < n; ++e)
      min_root[static_cast<size_t>(e)] =
          std::min(min_root[static_cast<size_t>(e)], bodies.at(bodies.body_position, 2, e));
    if (t < s) continue;
    queries.clear();
    for (int e = 0; e < n; ++e)
      queries.push_back(
          {e, targets[static_cast<size_t>(e)], t + 1 - s, anchors[static_cast<size_t>(e)]});
    rollout.encoder().reference(queries, 0, frames);
    for (int e = 0; e < n; ++e) {
      const auto i = static_cast<size_t>(e);
      if (rollout.diverged(e)) continue;
      simulated[i].push_back(step_values(bodies, e));
      reference[i].push_back(step_values(frames, e));
      if (match_steps[i] == 0 && simulated[i].size() >= w &&
          features_match(window_mean(simulated[i], w), window_mean(reference[i], w)))
        match_steps[i] = static_cast<int>(simulated[i].size());
    }
  }
  upright.assign(static_cast<size_t>(n), 0);
  for (int e = 0; e < n; ++e) {
    const auto i = static_cast<size_t>(e);
    upright[i] = !rollout.diverged(e) && min_root[i] > kUprightHeight;
    if (rollout.diverged(e)) match_steps[i] = 0;
  }
}

void add_transitions(const engine::Model& model,
                     std::shared_ptr<const humanoid::MotionLibrary> motions,
                     const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                     const EditingBenchmarkConfig& config, double control_dt,
                     LevelEditingScores& scores) {
  std::vector<int> clips;
  for (const std::string& name : config.transition_clips)
    clips.push_back(clip_index(*motions, name));
  std::vector<double> match_s;
  for (const int a : clips) {
    std::vector<int> targets;
    for (const int b : clips)
      if (b != a) targets.push_back(b);
    if (targets.empty()) continue;
    std::vector<uint8_t> upright;
    std::vector<int> match_steps;
    transitions_from(model, motions, env, pyramid, config, scores.level, a, targets, upright,
                     match_steps);
    for (size_t i = 0; i < targets.size(); ++i) {
      ++scores.transitions;
      scores.upright += upright[i];
      if (match_steps[i] > 0) {
        ++scores.matched;
        match_s.push_back(match_steps[i] * control_dt);
      }
    }
  }
  std::sort(match_s.begin(), match_s.end());
  const size_t m = match_s.size();
  scores.median_match_s = m == 0   ? std::numeric_limits<double>::quiet_NaN()
                          : m % 2 ? match_s[m / 2]
                                  : 0.5 * (match_s[m / 2 - 1] + match_s[m / 2]);
}

void add_edits(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
               const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
               const EditingBenchmarkConfig& config, LevelEditingScores& scores) {
  double locality = 0.0;
  scores.decay_m.assign(static_cast<size_t>(config.edit_window), 0.0);
  int curves = 0;
  for (const std::string& name : config.edit_clips) {
    EditConfig c;
    c.level = scores.level;
    c.clip = clip_index(*motions, name);
    c.edit_step = config.edit_step;
    c.window = config.edit_window;
    c.size = config.edit_size;
    c.directions = config.edit_directions;
    c.tolerance = config.edit_tolerance;
    c.seed = config.seed;
    const EditResult r = edit_locality(model, motions, env, pyramid, c);
    scores.edit_diverged += r.diverged;
    for (size_t d = 0; d < r.locality.size(); ++d) {
      ++scores.edits;
      scores.settled += r.settled[d];
      locality += r.locality[d];
    }
    if (r.locality.empty()) continue;
    ++curves;
    for (size_t i = 0; i < r.decay_m.size(); ++i) scores.decay_m[i] += r.decay_m[i];
  }
  for (double& v : scores.decay_m) {
    v = curves ? v / curves : 0.0;
    scores.edit_peak_m = std::max(scores.edit_peak_m, v);
  }
  scores.mean_locality_steps =
      scores.edits ? locality / scores.edits : std::numeric_limits<double>::quiet_NaN();
}

void add_traversal(const engine::Model& model,
                   std::shared_ptr<const humanoid::MotionLibrary> motions,
                   const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                   const EditingBenchmarkConfig& config, LevelEditingScores& scores) {
  TraversalConfig c;
  c.level = scores.level;
  c.clip = clip_index(*motions, config.traversal_clip);
  c.steps = config.traversal_steps;
  c.seed = config.seed;
  const TraversalResult r = traverse_latents(model, motions, env, pyramid, c);
  for (size_t i = 0; i < r.ranking.size() && i < 3; ++i)
    scores.top_effects_m.push_back(r.effect_m[static_cast<size_t>(r.ranking[i])]);
  std::vector<double> effects = r.effect_m;
  std::sort(effects.begin(), effects.end());
  const size_t m = effects.size();
  scores.median_effect_m =
      m == 0 ? 0.0 : (m % 2 ? effects[m / 2] : 0.5 * (effects[m / 2 - 1] + effects[m / 2]));
  scores.participation_ratio = r.participation_ratio;
  scores.traversal_falls = r.falls;
  scores.traversal_diverged = r.diverged;
}

std::string number(const char* format, double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

std::string list(const std::vector<double>& values, const char* format) {
  std::string json = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) json += ", ";
    json += number(format, values[i]);
  }
  return json + "]";
}

}  // namespace

EditingBenchmark run_editing_benchmark(const engine::Model& model,
                                       std::shared_ptr<const humanoid::MotionLibrary> motions,
                                       const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                                       const EditingBenchmarkConfig& config,
                                       const std::function<void(const std::string&)>& progress) {
  const std::string who = "editing benchmark: ";
  if (config.segment_steps < 20 || config.segment_steps % 10 != 0)
    throw std::invalid_argument(who + "segment steps " + std::to_string(config.segment_steps) +
                                " must be a multiple of 10 of at least 20");
  if (config.match_window < 1 || config.match_window > config.segment_steps)
    throw std::invalid_argument(who + "match window must lie in [1, segment steps]");
  std::vector<int> levels = config.levels;
  if (levels.empty())
    for (int l = 1; l <= pyramid.num_levels(); ++l) levels.push_back(l);
  for (const int l : levels)
    if (l < 1 || l > pyramid.num_levels())
      throw std::invalid_argument(who + "level " + std::to_string(l) + " of a pyramid with " +
                                  std::to_string(pyramid.num_levels()) + " level(s)");
  EditingBenchmark benchmark;
  benchmark.control_dt = rl::TrackingTaskConfig{}.control_dt;
  const auto report = [&](const std::string& line) {
    if (progress) progress(line);
  };
  for (const int level : levels) {
    LevelEditingScores scores;
    scores.level = level;
    scores.horizon = pyramid.level(level).spec().horizon;
    std::string z = "z";  // (not "z" + to_string: GCC 12's -Wrestrict false positive)
    z += std::to_string(level);
    add_interpolation(model, motions, env, pyramid, config, scores);
    report(z + ": interpolation done");
    add_transitions(model, motions, env, pyramid, config, benchmark.control_dt, scores);
    report(z + ": transitions done");
    add_edits(model, motions, env, pyramid, config, scores);
    report(z + ": edits done");
    add_traversal(model, motions, env, pyramid, config, scores);
    report(z + ": traversal done");
    benchmark.levels.push_back(std::move(scores));
  }
  return benchmark;
}

std::string editing_benchmark_json(const EditingBenchmark& b, const EditingBenchmarkConfig& c) {
  char item[512];
  std::snprintf(item, sizeof(item),
                "{\"control_dt\": %.6f, \"segment_steps\": %d, \"match_window\": %d, "
                "\"edit_step\": %d, \"edit_window\": %d, \"edit_size\": %.4g, "
                "\"edit_tolerance_m\": %.4g, \"traversal_clip\": \"%s\", \"traversal_steps\": %d, \"seed\": %llu, "
                "\"levels\": [",
                b.control_dt, c.segment_steps, c.match_window, c.edit_step, c.edit_window,
                c.edit_size, c.edit_tolerance, c.traversal_clip.c_str(), c.traversal_steps,
                static_cast<unsigned long long>(c.seed));
  std::string json = item;
  for (size_t i = 0; i < b.levels.size(); ++i) {
    const LevelEditingScores& s = b.levels[i];
    std::snprintf(item, sizeof(item),
                  "%s{\"level\": %d, \"horizon\": %d, \"interpolation\": {\"pairs\": %d, "
                  "\"separating_features\": %d, \"diverged_alphas\": %d, ",
                  i ? ", " : "", s.level, s.horizon, s.interpolation_pairs,
                  s.separating_features, s.interpolation_diverged);
    json += item;
    json += "\"monotonicity\": " + number("%.4f", s.monotonicity);
    json += ", \"jump_share\": " + number("%.4f", s.jump_share) + "}";
    std::snprintf(item, sizeof(item),
                  ", \"transition\": {\"pairs\": %d, \"upright\": %d, \"matched\": %d, ",
                  s.transitions, s.upright, s.matched);
    json += item;
    json += "\"upright_rate\": " +
            number("%.4f", s.transitions ? double(s.upright) / s.transitions : NAN);
    json += ", \"match_rate\": " +
            number("%.4f", s.transitions ? double(s.matched) / s.transitions : NAN);
    json += ", \"median_match_s\": " + number("%.4f", s.median_match_s) + "}";
    std::snprintf(item, sizeof(item),
                  ", \"edit\": {\"edits\": %d, \"settled\": %d, \"diverged\": %d, ", s.edits,
                  s.settled, s.edit_diverged);
    json += item;
    json += "\"mean_locality_steps\": " + number("%.3f", s.mean_locality_steps);
    json += ", \"peak_m\": " + number("%.5f", s.edit_peak_m);
    json += ", \"decay_m\": " + list(s.decay_m, "%.5f") + "}";
    json += ", \"traversal\": {\"top_effects_m\": " + list(s.top_effects_m, "%.5f");
    json += ", \"median_effect_m\": " + number("%.5f", s.median_effect_m);
    json += ", \"participation_ratio\": " + number("%.3f", s.participation_ratio);
    std::snprintf(item, sizeof(item), ", \"falls\": %d, \"diverged\": %d}}", s.traversal_falls,
                  s.traversal_diverged);
    json += item;
  }
  return json + "]}";
}

}  // namespace mpyr::pyramid
