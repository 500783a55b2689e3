// Latent transition: one env through the clip sequence, each clip re-anchored where its segment
// starts; per-segment fall, distance and speed.
#include "pyramid/latent_transition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "engine/trajectory.hpp"
#include "humanoid/clip_selection.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/trajectory_poses.hpp"
#include "pyramid/probe_rollout.hpp"

namespace mpyr::pyramid {

TransitionResult transition_latents(const engine::Model& model,
                                    std::shared_ptr<const humanoid::MotionLibrary> motions,
                                    rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                    const TransitionConfig& config,
                                    const std::optional<std::string>& recording) {
  const std::string who = "transition_latents: ";
  if (config.level < 1 || config.level > pyramid.num_levels())
    throw std::invalid_argument(who + "level " + std::to_string(config.level) +
                                " of a pyramid with " + std::to_string(pyramid.num_levels()) +
                                " level(s)");
  const std::vector<int> clips =
      humanoid::parse_clip_list(config.clips, *motions, who + "clips", true);
  const int horizon = pyramid.level(config.level).spec().horizon, steps = config.segment_steps;
  if (steps < 2 * horizon || steps % horizon != 0)
    throw std::invalid_argument(who + "segment steps " + std::to_string(steps) +
                                " must be a multiple of H_" + std::to_string(config.level) + " = " +
                                std::to_string(horizon) + " and at least " +
                                std::to_string(2 * horizon));
  const int segments = static_cast<int>(clips.size());
  ProbeRollout rollout(model, motions, std::move(env), pyramid, config.level, clips[0], 1,
                       segments * steps, config.seed);
  const int latent = pyramid.level(config.level).spec().latent_dim;
  TransitionResult result;
  result.level = config.level;
  result.horizon = horizon;
  result.segment_steps = steps;

  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  engine::TrajectoryRecorder recorder(model, 1, rollout.control_dt());
  std::vector<float> ghost(static_cast<size_t>(model.nbody()) * 7);
  humanoid::MotionFrameBatch reference;
  const auto capture = [&](const ClipQuery& query, int offset, int segment) {
    rollout.encoder().reference({&query, 1}, offset, reference);
    humanoid::trajectory_poses(model, layout, reference, 1, ghost);
    recorder.capture(rollout.state());
    recorder.capture_reference("reference", ghost);
    const float value = static_cast<float>(segment);
    recorder.capture_channel("segment", {&value, 1});
  };
  if (recording) {
    std::string label = "z";  // (not "z" + to_string: GCC 12's -Wrestrict false positive)
    label += std::to_string(config.level);
    label += " transition";
    for (const int c : clips) label += " " + motions->clip(c).name;
    recorder.set_label(std::move(label));
    capture({0, clips[0], 0, std::nullopt}, 0, 0);
  }
  std::vector<float> z(static_cast<size_t>(latent));
  for (int k = 0; k < segments; ++k) {
    TransitionSegment segment;
    const int clip = clips[static_cast<size_t>(k)];
    segment.clip = motions->clip(clip).name;
    segment.first_step = k * steps;
    segment.end_step = (k + 1) * steps;
    std::optional<humanoid::HorizontalAnchor> anchor;
    if (k > 0) {  // the clip's time-0 Pelvis onto the humanoid's
      const ClipQuery start{0, clip, 0, std::nullopt};
      rollout.encoder().reference({&start, 1}, 0, reference);
      anchor = humanoid::anchor_onto(reference, 0, rollout.bodies(), 0);
      segment.anchor_yaw = anchor->yaw;
    }
    MotionFeatureSums features, reference_features;
    double distance = 0.0;
    int distance_steps = 0;
    for (int j = 0; j < steps; ++j) {
      // the clip's step: j, or the steps since a restart of a diverged lane within the segment
      const ClipQuery query{0, clip, std::min(j, rollout.episode_step(0)), anchor};
      if (rollout.boundary()[0]) {
        rollout.encoder().encode(rollout.bodies(), rollout.observations(), rollout.obs_width(),
                                 {&query, 1}, z.data());
        std::copy(z.begin(), z.end(), rollout.top_latents());
      }
      rollout.step();
      const ClipQuery reached{0, clip, std::min(j + 1, rollout.episode_step(0)), anchor};
      if (recording) capture(reached, 0, k);
      rollout.encoder().reference({&reached, 1}, 0, reference);  // the frame of the state reached
      const humanoid::MotionFrameBatch& bodies = rollout.bodies();
      std::vector<double> p(72);
      for (int c = 0; c < 72; ++c)
        p[static_cast<size_t>(c)] = bodies.at(bodies.body_position, c, 0);
      result.positions.push_back(std::move(p));
      if (rollout.diverged(0)) {  // the figures stop at the last valid state
        if (result.diverged_at == 0) result.diverged_at = segment.first_step + j + 1;
        continue;
      }
      features.add(bodies, 0);
      reference_features.add(reference, 0);
      if (j >= horizon) {
        distance += mean_body_distance(bodies, 0, reference, 0);
        ++distance_steps;
      }
    }
    segment.features = features.mean();
    segment.reference_root_speed = reference_features.mean().root_speed;
    segment.distance =
        distance_steps ? distance / distance_steps : std::numeric_limits<double>::quiet_NaN();
    segment.diverged = rollout.diverged(0);  // in this segment or before it
    result.stable = result.stable && !segment.features.fell() && !segment.diverged;
    result.segments.push_back(std::move(segment));
  }
  if (recording) {
    recorder.write(*recording);
    std::fprintf(stderr, "probe transition: trajectory %s (1 env, reference ghost)\n",
                 recording->c_str());
  }
  return result;
}

std::string transition_json(const TransitionResult& r) {
  const auto number = [](const char* format, double v) -> std::string {
    if (!std::isfinite(v)) return "null";
    char text[32];
    std::snprintf(text, sizeof(text), format, v);
    return text;
  };
  char item[256];
  std::snprintf(item, sizeof(item),
                "{\"level\": %d, \"horizon\": %d, \"segment_steps\": %d, \"stable\": %s, "
                "\"diverged_at\": %d, \"segments\": [",
                r.level, r.horizon, r.segment_steps, r.stable ? "true" : "false", r.diverged_at);
  std::string json = item;
  for (size_t i = 0; i < r.segments.size(); ++i) {
    const TransitionSegment& s = r.segments[i];
    std::snprintf(item, sizeof(item),
                  "%s{\"clip\": \"%s\", \"first_step\": %d, \"end_step\": %d, "
                  "\"anchor_yaw_rad\": %.4f, \"valid_steps\": %d, \"fell\": %s, \"diverged\": %s",
                  i ? ", " : "", s.clip.c_str(), s.first_step, s.end_step, s.anchor_yaw,
                  s.features.steps, s.features.fell() ? "true" : "false",
                  s.diverged ? "true" : "false");
    json += item;
    json += ", \"min_root_height_m\": " + number("%.4f", s.features.min_root_height);
    json += ", \"distance_m\": " + number("%.5f", s.distance);
    json += ", \"root_speed_mps\": " + number("%.4f", s.features.root_speed);
    json += ", \"reference_root_speed_mps\": " + number("%.4f", s.reference_root_speed);
    json += ", \"root_height_m\": " + number("%.4f", s.features.root_height);
    json += ", \"foot_contact_rate\": " + number("%.4f", s.features.foot_contact) + "}";
  }
  return json + "]}";
}

}  // namespace mpyr::pyramid
