// Independent rollouts for the interpolation and transition probe tests, built from the same
// runtime calls as the probes but not through them: the tracking latent controller
// (LevelController, encoder mean) on free-running envs of one clip, driven as the tracking
// evaluator drives it; and a hand-built loop that tracks another clip re-anchored onto clip A's
// start state. Both over `envs` envs, because a row's float rounding in the networks depends on
// the size of the batch it is in (docs/nn.md): compare env i with env i of a probe batch of as
// many envs. Body positions [env][step][72] after each control step.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "humanoid/body_state.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/reference_anchor.hpp"
#include "pyramid/clip_encoder.hpp"
#include "pyramid/level_controller.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid::probe_testing {

using Positions = std::vector<std::vector<double>>;

// The seeded decoders' actions are large enough that the physics diverges within a few steps
// (and the envs restart); a tenth of D1's output layer keeps the rollouts on their feet, so that
// the tests compare whole rollouts.
inline void calm(PyramidModel& pyramid) {
  nn::Mlp<float>& decoder = pyramid.level(1).decoder();
  const int last = decoder.num_layers() - 1;
  for (int i = 0; i < decoder.layer_in(last) * decoder.layer_out(last); ++i)
    decoder.weight(last)[i] *= 0.1f;
  for (int i = 0; i < decoder.layer_out(last); ++i) decoder.bias(last)[i] *= 0.1f;
}

struct FreeRun {
  std::shared_ptr<rl::TrackingTask> task;
  std::unique_ptr<rl::HumanoidEnv> env;
};

inline FreeRun free_run(const engine::Model& model,
                        std::shared_ptr<const humanoid::MotionLibrary> motions, int clip, int steps,
                        int envs) {
  rl::TrackingTaskConfig task;
  task.free_run = true;
  task.fixed_clips.assign(static_cast<size_t>(envs), clip);
  rl::HumanoidEnvConfig env;
  env.num_envs = envs;
  env.max_episode_steps = steps + 1;
  FreeRun run;
  run.task = std::make_shared<rl::TrackingTask>(model, motions, task);
  run.env = std::make_unique<rl::HumanoidEnv>(model, env, run.task);
  return run;
}

inline void add_positions(const engine::Model& model, const rl::HumanoidEnv& env,
                          std::vector<Positions>& positions) {
  humanoid::MotionFrameBatch frames;
  humanoid::body_state_from_engine(model, humanoid::HingeLayout::build(model), env.state(), frames);
  positions.resize(static_cast<size_t>(env.num_envs()));
  for (int e = 0; e < env.num_envs(); ++e) {
    std::vector<double> p(72);
    for (int c = 0; c < 72; ++c) p[static_cast<size_t>(c)] = frames.at(frames.body_position, c, e);
    positions[static_cast<size_t>(e)].push_back(std::move(p));
  }
}

inline std::vector<Positions> controller_rollout(
    const engine::Model& model, PyramidModel& pyramid,
    std::shared_ptr<const humanoid::MotionLibrary> motions, int level, int clip, int steps,
    int envs) {
  FreeRun run = free_run(model, motions, clip, steps, envs);
  LevelController controller(pyramid, level, LatentChoice::EncoderMean);
  controller.attach_task(*run.task, run.env->state());
  rl::VecEnvStep step = run.env->reset(1);
  std::vector<uint8_t> started(static_cast<size_t>(envs), 1);
  std::vector<float> actions(static_cast<size_t>(envs) * run.env->action_dim());
  std::vector<Positions> positions;
  for (int t = 0; t < steps; ++t) {
    controller.begin_episodes(started.data(), envs);
    controller.act(step.observations.data(), envs, actions.data());
    step = run.env->step(actions.data());
    for (int e = 0; e < envs; ++e)  // a restarted (diverged) env's controller restarts with it
      started[static_cast<size_t>(e)] =
          step.terminated[static_cast<size_t>(e)] || step.truncated[static_cast<size_t>(e)];
    add_positions(model, *run.env, positions);
  }
  return positions;
}

// From clip `start`'s start state, the encoder means of clip `tracked` re-anchored there.
inline std::vector<Positions> anchored_rollout(
    const engine::Model& model, PyramidModel& pyramid,
    std::shared_ptr<const humanoid::MotionLibrary> motions, int level, int start, int tracked,
    int steps, int envs) {
  FreeRun run = free_run(model, motions, start, steps, envs);
  PyramidRuntime runtime(pyramid, level, envs);
  ClipEncoder encoder(motions, pyramid.level(level), run.task->config().control_dt);
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  rl::VecEnvStep step = run.env->reset(1);
  humanoid::MotionFrameBatch bodies, origin;
  humanoid::body_state_from_engine(model, layout, run.env->state(), bodies);
  motions->sample(std::vector<int>{tracked}, std::vector<double>{0.0}, origin);
  std::vector<humanoid::HorizontalAnchor> anchors;
  for (int e = 0; e < envs; ++e) anchors.push_back(humanoid::anchor_onto(origin, 0, bodies, e));
  const int proprio = pyramid.level(1).spec().proprio_dim, width = run.env->obs_dim();
  const int latent = pyramid.level(level).spec().latent_dim;
  std::vector<float> actions(static_cast<size_t>(envs) * run.env->action_dim());
  std::vector<float> sp(static_cast<size_t>(envs) * proprio), z;
  std::vector<Positions> positions;
  std::vector<int> episode_step(static_cast<size_t>(envs), 0);
  std::vector<uint8_t> ended(static_cast<size_t>(envs));
  for (int t = 0; t < steps; ++t) {
    std::vector<ClipQuery> queries;
    for (int e = 0; e < envs; ++e)
      if (runtime.top_boundary()[static_cast<size_t>(e)])
        queries.push_back(
            {e, tracked, episode_step[static_cast<size_t>(e)], anchors[static_cast<size_t>(e)]});
    z.resize(queries.size() * latent);
    encoder.encode(bodies, step.observations.data(), width, queries, z.data());
    for (size_t i = 0; i < queries.size(); ++i)
      std::copy_n(z.data() + i * latent, latent,
                  runtime.top_latents() + static_cast<size_t>(queries[i].env) * latent);
    for (int e = 0; e < envs; ++e)
      std::copy_n(step.observations.data() + static_cast<size_t>(e) * width, proprio,
                  sp.data() + static_cast<size_t>(e) * proprio);
    runtime.step(sp.data(), actions.data());
    step = run.env->step(actions.data());
    for (int e = 0; e < envs; ++e) {  // a diverged env restarts at the start, a new block
      const auto i = static_cast<size_t>(e);
      ended[i] = step.terminated[i] || step.truncated[i];
      episode_step[i] = ended[i] ? 0 : episode_step[i] + 1;
    }
    runtime.begin_episodes(ended.data());
    humanoid::body_state_from_engine(model, layout, run.env->state(), bodies);
    add_positions(model, *run.env, positions);
  }
  return positions;
}

}  // namespace mpyr::pyramid::probe_testing
