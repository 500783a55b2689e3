// ProbeRollout: the free-running tracking env from the clip's start, the runtime over it.
#include "pyramid/probe_rollout.hpp"

#include <cstring>

#include "humanoid/body_state.hpp"

namespace mpyr::pyramid {
namespace {

rl::TrackingTaskConfig task_config(int start_clip, int num_envs, uint64_t seed) {
  rl::TrackingTaskConfig config;
  config.seed = seed;
  config.free_run = true;
  config.fixed_clips.assign(static_cast<size_t>(num_envs), start_clip);
  return config;
}

rl::HumanoidEnvConfig env_config(rl::HumanoidEnvConfig env, int num_envs, int steps) {
  env.num_envs = num_envs;
  env.max_episode_steps = steps + 1;
  return env;
}

}  // namespace

ProbeRollout::ProbeRollout(const engine::Model& model,
                           std::shared_ptr<const humanoid::MotionLibrary> motions,
                           rl::HumanoidEnvConfig env, PyramidModel& pyramid, int level,
                           int start_clip, int num_envs, int steps, uint64_t seed)
    : model_(model),
      layout_(humanoid::HingeLayout::build(model)),
      task_(std::make_shared<rl::TrackingTask>(model, motions,
                                               task_config(start_clip, num_envs, seed))),
      env_(model, env_config(std::move(env), num_envs, steps), task_),
      runtime_(pyramid, level, num_envs),
      encoder_(motions, pyramid.level(level), task_->config().control_dt) {
  step_ = env_.reset(seed);
  const std::vector<uint8_t> started(static_cast<size_t>(num_envs), 1);
  runtime_.begin_episodes(started.data());  // as LevelController does at the first episodes
  humanoid::body_state_from_engine(model_, layout_, env_.state(), bodies_);
  proprio_.resize(static_cast<size_t>(num_envs) * pyramid.level(1).spec().proprio_dim);
  actions_.resize(static_cast<size_t>(num_envs) * env_.action_dim());
  diverged_.assign(static_cast<size_t>(num_envs), 0);
  ended_.assign(static_cast<size_t>(num_envs), 0);
  episode_step_.assign(static_cast<size_t>(num_envs), 0);
}

void ProbeRollout::step() {
  const int n = num_envs(), width = obs_width();
  const int proprio = static_cast<int>(proprio_.size()) / n;
  for (int e = 0; e < n; ++e)
    std::memcpy(proprio_.data() + static_cast<size_t>(e) * proprio,
                step_.observations.data() + static_cast<size_t>(e) * width,
                sizeof(float) * proprio);
  runtime_.step(proprio_.data(), actions_.data());
  step_ = env_.step(actions_.data());
  bool any_ended = false;
  for (int e = 0; e < n; ++e) {  // free run, capped past the last step: only flagged lanes end
    const auto i = static_cast<size_t>(e);
    ended_[i] = step_.terminated[i] || step_.truncated[i];
    diverged_[i] = diverged_[i] || ended_[i];
    episode_step_[i] = ended_[i] ? 0 : episode_step_[i] + 1;
    any_ended = any_ended || ended_[i];
  }
  if (any_ended) runtime_.begin_episodes(ended_.data());
  humanoid::body_state_from_engine(model_, layout_, env_.state(), bodies_);
  ++steps_done_;
}

}  // namespace mpyr::pyramid
