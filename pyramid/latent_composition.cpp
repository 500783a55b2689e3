// Latent composition: clip A's level-C context, clip B's level-m edits added through the
// runtime's residual path; the source rollout (B at level m alone); what each weight inherits.
#include "pyramid/latent_composition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "engine/trajectory.hpp"
#include "humanoid/clip_selection.hpp"
#include "pyramid/probe_rollout.hpp"
#include "pyramid/two_clip_scores.hpp"

namespace mpyr::pyramid {
namespace {

void check(const humanoid::MotionLibrary& motions, const PyramidModel& pyramid,
           const CompositionConfig& config, std::vector<int>& clips) {
  const std::string who = "compose_latents: ";
  const int levels = pyramid.num_levels();
  if (config.context_level < 2 || config.context_level > levels)
    throw std::invalid_argument(who + "context level " + std::to_string(config.context_level) +
                                " of a pyramid with " + std::to_string(levels) +
                                " level(s) (2 .. " + std::to_string(levels) + " expected)");
  if (config.edit_level < 1 || config.edit_level >= config.context_level)
    throw std::invalid_argument(who + "edit level " + std::to_string(config.edit_level) +
                                " must be below the context level " +
                                std::to_string(config.context_level));
  clips = humanoid::parse_clip_list(config.clips, motions, who + "clips", true);
  if (clips.size() != 2)
    throw std::invalid_argument(who + "clips '" + config.clips + "': two names A,B expected");
  if (config.weights.empty()) throw std::invalid_argument(who + "no weights");
  for (size_t i = 0; i < config.weights.size(); ++i) {
    const double w = config.weights[i];
    char text[96];
    if (!(w >= 0.0) || !std::isfinite(w)) {
      std::snprintf(text, sizeof(text), "weight %g is not a finite number >= 0", w);
      throw std::invalid_argument(who + text);
    }
    if (i > 0 && !(w > config.weights[i - 1])) {
      std::snprintf(text, sizeof(text), "weights must increase (%g after %g)", w,
                    config.weights[i - 1]);
      throw std::invalid_argument(who + text);
    }
  }
  if (config.steps < 1) throw std::invalid_argument(who + "steps must be >= 1");
}

ComposedRollout scored(const TwoClipScores& scores, int env, double weight) {
  ComposedRollout r;
  r.weight = weight;
  r.features = scores.features(env);
  r.distance_a = scores.distance_a(env);
  r.distance_b = scores.distance_b(env);
  r.diverged_at = scores.diverged_at(env);
  r.positions = scores.positions(env);
  return r;
}

// Clip B tracked at the edit level from clip A's start: the edit's source alone.
ComposedRollout source_rollout(const engine::Model& model,
                               std::shared_ptr<const humanoid::MotionLibrary> motions,
                               rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                               const CompositionConfig& config, int a, int b) {
  const int level = config.edit_level, latent = pyramid.level(level).spec().latent_dim;
  ProbeRollout rollout(model, motions, std::move(env), pyramid, level, a, 1, config.steps,
                       config.seed);
  TwoClipScores scores(a, b, anchors_onto_envs(rollout, b));
  const std::vector<int> only = {0};
  std::vector<float> means;
  for (int t = 0; t < config.steps; ++t) {
    if (rollout.boundary()[0]) {
      scores.encode(rollout.encoder(), rollout, only, latent, means);
      std::copy_n(means.data() + latent, latent, rollout.top_latents());  // B's row
    }
    rollout.step();
    scores.add(rollout, t + 1);
  }
  return scored(scores, 0, 1.0);
}

std::string number(const char* format, double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

std::string rollout_json(const ComposedRollout& r) {
  char item[160];
  std::snprintf(item, sizeof(item), "{\"weight\": %.4f, \"valid_steps\": %d, \"diverged_at\": %d",
                r.weight, r.features.steps, r.diverged_at);
  std::string json = item;
  const auto values = feature_values(r.features);
  for (int f = 0; f < kFeatureCount; ++f) {
    json += ", \"";
    json += kFeatureNames[static_cast<size_t>(f)];
    json += "\": " + number("%.5f", values[static_cast<size_t>(f)]);
  }
  json += ", \"min_root_height_m\": " + number("%.4f", r.features.min_root_height);
  json += ", \"fell\": ";
  json += r.features.fell() ? "true" : "false";
  json += ", \"distance_a_m\": " + number("%.5f", r.distance_a);
  json += ", \"distance_b_m\": " + number("%.5f", r.distance_b);
  if (!r.inherited.empty()) {
    json += ", \"inherited\": {";
    for (int f = 0; f < kFeatureCount; ++f) {
      json += f ? ", \"" : "\"";
      json += kFeatureNames[static_cast<size_t>(f)];
      json += "\": " + number("%.4f", r.inherited[static_cast<size_t>(f)]);
    }
    json += "}";
  }
  return json + "}";
}

}  // namespace

CompositionResult compose_latents(const engine::Model& model,
                                  std::shared_ptr<const humanoid::MotionLibrary> motions,
                                  rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                  const CompositionConfig& config,
                                  const std::optional<std::string>& recording) {
  std::vector<int> clips;
  check(*motions, pyramid, config, clips);
  const int a = clips[0], b = clips[1];
  const int n = static_cast<int>(config.weights.size());
  const int context = config.context_level, edit = config.edit_level;
  const int context_latent = pyramid.level(context).spec().latent_dim;
  const int edit_latent = pyramid.level(edit).spec().latent_dim;
  const int edit_horizon = pyramid.level(edit).spec().horizon;
  CompositionResult result;
  result.context_level = context;
  result.edit_level = edit;
  result.steps = config.steps;
  result.clip_a = motions->clip(a).name;
  result.clip_b = motions->clip(b).name;
  result.source = source_rollout(model, motions, env, pyramid, config, a, b);

  ProbeRollout rollout(model, motions, std::move(env), pyramid, context, a, n, config.steps,
                       config.seed);
  ClipEncoder edit_encoder(motions, pyramid.level(edit), rollout.control_dt());
  TwoClipScores scores(a, b, anchors_onto_envs(rollout, b));
  result.anchor_yaw = scores.anchors_b()[0].yaw;
  std::vector<float> residual(static_cast<size_t>(n) * edit_latent, 0.0f);
  rollout.set_residual(edit, residual.data());

  engine::TrajectoryRecorder recorder(model, n, rollout.control_dt());
  if (recording) {
    recorder.set_env_labels(value_labels("w", config.weights));
    std::string label = "z";  // (not "z" + to_string: GCC 12's -Wrestrict false positive)
    label += std::to_string(context);
    label += " " + result.clip_a + " with z";
    label += std::to_string(edit);
    label += " edits from " + result.clip_b;
    recorder.set_label(std::move(label));
    recorder.capture(rollout.state());
  }
  std::vector<float> means;
  std::vector<int> deciding;
  for (int t = 0; t < config.steps; ++t) {
    // the context: z_C = q_C(A) at the level-C boundaries
    deciding.clear();
    for (int e = 0; e < n; ++e)
      if (rollout.boundary()[static_cast<size_t>(e)]) deciding.push_back(e);
    scores.encode(rollout.encoder(), rollout, deciding, context_latent, means);
    for (size_t i = 0; i < deciding.size(); ++i)
      std::copy_n(means.data() + i * context_latent, context_latent,
                  rollout.top_latents() + static_cast<size_t>(deciding[i]) * context_latent);
    // the edits: w (q_m(B) - q_m(A)) at the level-m boundaries, added where z_m is decoded
    deciding.clear();
    for (int e = 0; e < n; ++e)
      if (rollout.block_step(e) % edit_horizon == 0) deciding.push_back(e);
    scores.encode(edit_encoder, rollout, deciding, edit_latent, means);
    const size_t rows = deciding.size();
    for (size_t i = 0; i < rows; ++i) {
      const int e = deciding[i];
      const double w = config.weights[static_cast<size_t>(e)];
      const float* za = means.data() + i * edit_latent;
      const float* zb = means.data() + (rows + i) * edit_latent;
      float* dz = residual.data() + static_cast<size_t>(e) * edit_latent;
      for (int k = 0; k < edit_latent; ++k)
        dz[k] = static_cast<float>(w * (static_cast<double>(zb[k]) - static_cast<double>(za[k])));
    }
    rollout.step();
    if (recording) recorder.capture(rollout.state());
    scores.add(rollout, t + 1);
  }
  if (recording) {
    recorder.write(*recording);
    std::fprintf(stderr, "probe compose: trajectory %s (%d envs, env i = weight i)\n",
                 recording->c_str(), n);
  }
  for (int e = 0; e < n; ++e)
    result.rollouts.push_back(scored(scores, e, config.weights[static_cast<size_t>(e)]));
  const ComposedRollout& base = result.rollouts[0];
  const auto from = feature_values(base.features), to = feature_values(result.source.features);
  const bool comparable = !base.diverged() && !result.source.diverged();
  for (ComposedRollout& r : result.rollouts) {
    const auto values = feature_values(r.features);
    r.inherited.resize(kFeatureCount);
    for (int f = 0; f < kFeatureCount; ++f) {
      const auto i = static_cast<size_t>(f);
      const double span = to[i] - from[i];
      r.inherited[i] = comparable && !r.diverged() && std::fabs(span) >= kFeatureTolerances[i]
                           ? (values[i] - from[i]) / span + 0.0  // (+ 0.0: no -0)
                           : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return result;
}

std::string composition_json(const CompositionResult& r) {
  char item[320];
  std::snprintf(item, sizeof(item),
                "{\"context_level\": %d, \"edit_level\": %d, \"steps\": %d, \"clip_a\": \"%s\", "
                "\"clip_b\": \"%s\", \"anchor_yaw_rad\": %.4f, \"weights\": [",
                r.context_level, r.edit_level, r.steps, r.clip_a.c_str(), r.clip_b.c_str(),
                r.anchor_yaw);
  std::string json = item;
  for (size_t i = 0; i < r.rollouts.size(); ++i) {
    if (i) json += ", ";
    json += rollout_json(r.rollouts[i]);
  }
  return json + "], \"source\": " + rollout_json(r.source) + "}";
}

}  // namespace mpyr::pyramid
