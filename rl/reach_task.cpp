// ReachTask targets, observations and reward.
#include "rl/reach_task.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "humanoid/smpl_skeleton.hpp"
#include "rl/heading.hpp"

namespace mpyr::rl {

ReachTask::ReachTask(const engine::Model& model, const engine::StepConfig& physics,
                     std::shared_ptr<const humanoid::MotionLibrary> motions,
                     DownstreamTaskConfig config, ReachTaskConfig reach)
    : DownstreamTask(model, physics, std::move(motions), std::move(config)),
      reach_(std::move(reach)),
      hand_(humanoid::smpl_joint_index(reach_.hand)) {
  if (hand_ < 0)
    throw std::invalid_argument("ReachTask: hand '" + reach_.hand + "' is not an SMPL body");
}

void ReachTask::draw_goals(std::span<const int> envs, std::span<const GoalDraw> draws,
                           const humanoid::MotionFrameBatch& humanoid, float* goals) {
  for (size_t i = 0; i < envs.size(); ++i) {
    const int e = envs[i];
    float* goal = goals + static_cast<size_t>(e) * 3;
    goal[0] = static_cast<float>(humanoid.at(humanoid.body_position, 0, e) +
                                 draws[i].uniform(0, -reach_.reach, reach_.reach));
    goal[1] = static_cast<float>(humanoid.at(humanoid.body_position, 1, e) +
                                 draws[i].uniform(1, -reach_.reach, reach_.reach));
    goal[2] = static_cast<float>(draws[i].uniform(2, reach_.min_height, reach_.max_height));
  }
}

void ReachTask::observe_goals(const engine::BatchState<float>&,
                              const humanoid::MotionFrameBatch& humanoid, const float* goals,
                              const uint8_t* mask, float* out, int stride) {
  for (int e = 0; e < humanoid.num_envs; ++e) {
    if (mask && !mask[e]) continue;
    const float* goal = goals + static_cast<size_t>(e) * 3;
    double lx, ly;
    RootHeading(humanoid, e)
        .to_local(goal[0] - humanoid.at(humanoid.body_position, 0, e),
                  goal[1] - humanoid.at(humanoid.body_position, 1, e), lx, ly);
    float* row = out + static_cast<size_t>(e) * stride;
    row[0] = static_cast<float>(lx);
    row[1] = static_cast<float>(ly);
    row[2] = static_cast<float>(goal[2] - humanoid.at(humanoid.body_position, 2, e));
  }
}

void ReachTask::reward(const engine::BatchState<float>&, const humanoid::MotionFrameBatch& humanoid,
                       const float* goals, float* rewards) {
  for (int e = 0; e < humanoid.num_envs; ++e) {
    const float* goal = goals + static_cast<size_t>(e) * 3;
    double squared = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = humanoid.at(humanoid.body_position, 3 * hand_ + a, e) - goal[a];
      squared += d * d;
    }
    rewards[e] = static_cast<float>(std::exp(-reach_.error_scale * squared));
  }
}

void ReachTask::record(engine::TrajectoryRecorder& recorder) const {
  const int n = recorder.trajectory().env_count;
  std::vector<float> poses(static_cast<size_t>(n) * 7, 0.0f);
  for (int e = 0; e < n; ++e) {
    const auto g = goal(e);
    float* p = poses.data() + static_cast<size_t>(e) * 7;
    p[0] = g[0];
    p[1] = g[1];
    p[2] = g[2];
    p[3] = 1.0f;
  }
  recorder.capture_object("target", engine::GeomType::Sphere, {0.06f, 0.0f, 0.0f},
                          {0.2f, 0.7f, 0.3f, 1.0f}, poses);
}

}  // namespace mpyr::rl
