// TrackingTask's episode starts for the second teacher: held-out clips are never drawn (with the
// library's weights and with focusing weights alike), perturbed starts move a share of episodes
// off the reference within the hinge ranges and leave the others exactly on it, the draws are a
// function of (seed, env, episode), and a checkpoint carries both settings to a resumed task.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "tracking_fixture.hpp"
#include "humanoid/hinge_layout.hpp"
#include "nn/checkpoint.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl {
namespace {

using Fixture = testing_assets::TrackingFixture;
using testing_assets::episode_steps;

TEST(TrackingTaskStarts, HeldOutClipsAreNeverDrawn) {
  Fixture f;
  TrackingTaskConfig config;
  config.held_out_clips = {1, 3, 4};
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const auto env = f.env_for(task, 256);
  std::vector<int> drawn(static_cast<size_t>(f.motions->clip_count()), 0);
  for (int round = 0; round < 4; ++round) {
    if (round == 2) {  // focusing weights that favour a held-out clip change nothing for it
      std::vector<double> weights(static_cast<size_t>(f.motions->clip_count()), 0.25);
      weights[3] = 100.0;
      task->set_clip_weights(weights);
    }
    env->reset(static_cast<uint64_t>(round + 1));
    for (int e = 0; e < 256; ++e) ++drawn[static_cast<size_t>(task->clip_of(e))];
  }
  EXPECT_EQ(drawn[1] + drawn[3] + drawn[4], 0);
  EXPECT_GT(drawn[0], 0);
  EXPECT_GT(drawn[2], 0);
  // holding out every clip leaves nothing to draw: refused
  TrackingTaskConfig none;
  for (int c = 0; c < f.motions->clip_count(); ++c) none.held_out_clips.push_back(c);
  EXPECT_THROW(TrackingTask(f.model, f.motions, none), std::invalid_argument);
  TrackingTaskConfig outside;
  outside.held_out_clips = {f.motions->clip_count()};
  EXPECT_THROW(TrackingTask(f.model, f.motions, outside), std::invalid_argument);
}

// Hinge angles of env e in a state, as offsets from the same env of another.
double largest_hinge_change(const humanoid::HingeLayout& layout, const engine::BatchState<float>& a,
                            const engine::BatchState<float>& b, int e) {
  double largest = 0.0;
  for (size_t h = 0; h < humanoid::kHingeCount; ++h)
    largest = std::max(
        largest, std::fabs(static_cast<double>(a.q(layout.qpos[h], e)) - b.q(layout.qpos[h], e)));
  return largest;
}

TEST(TrackingTaskStarts, APerturbedShareStartsOffTheReferenceTheRestOnIt) {
  Fixture f;
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(f.model);
  constexpr int kEnvs = 400;
  TrackingTaskConfig plain;
  plain.seed = 7;
  TrackingTaskConfig perturbed = plain;
  perturbed.perturbation.share = 0.25;
  auto reference_task = std::make_shared<TrackingTask>(f.model, f.motions, plain);
  auto perturbed_task = std::make_shared<TrackingTask>(f.model, f.motions, perturbed);
  const auto reference_env = f.env_for(reference_task, kEnvs);
  const auto perturbed_env = f.env_for(perturbed_task, kEnvs);
  reference_env->reset(7);
  perturbed_env->reset(7);
  int moved = 0;
  for (int e = 0; e < kEnvs; ++e) {
    ASSERT_EQ(reference_task->clip_of(e),
              perturbed_task->clip_of(e));  // the same starts, perturbed or not
    const double change =
        largest_hinge_change(layout, perturbed_env->state(), reference_env->state(), e);
    const double push = std::hypot(
        perturbed_env->state().v(layout.root_dof, e) - reference_env->state().v(layout.root_dof, e),
        perturbed_env->state().v(layout.root_dof + 1, e) -
            reference_env->state().v(layout.root_dof + 1, e));
    if (change == 0.0) {
      EXPECT_EQ(push, 0.0) << "env " << e;
      continue;
    }
    ++moved;
    EXPECT_LT(change, 8 * perturbed.perturbation.hinge_sigma) << "env " << e;
    EXPECT_LE(push, perturbed.perturbation.push_speed + 1e-5) << "env " << e;
    for (size_t h = 0; h < humanoid::kHingeCount; ++h) {  // no hinge pushed past its range
      const double before = reference_env->state().q(layout.qpos[h], e),
                   after = perturbed_env->state().q(layout.qpos[h], e);
      EXPECT_GE(after, std::min(before, layout.range_lower[h]) - 1e-6);
      EXPECT_LE(after, std::max(before, layout.range_upper[h]) + 1e-6);
    }
  }
  // a binomial(400, 0.25) share: 100 +- 8.7; 5 sigma either side
  EXPECT_GT(moved, 56);
  EXPECT_LT(moved, 144);
  // the same seed draws the same perturbations
  auto again = std::make_shared<TrackingTask>(f.model, f.motions, perturbed);
  const auto again_env = f.env_for(again, kEnvs);
  again_env->reset(7);
  for (int e = 0; e < kEnvs; ++e)
    ASSERT_EQ(largest_hinge_change(layout, again_env->state(), perturbed_env->state(), e), 0.0);
}

TEST(TrackingTaskStarts, ACheckpointCarriesTheHeldOutClipsAndThePerturbation) {
  Fixture f;
  TrackingTaskConfig config;
  config.held_out_clips = {2, 5};
  config.perturbation.share = 0.3;
  config.perturbation.push_speed = 0.7;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const auto env = f.env_for(task, 8);
  env->reset(1);
  nn::Checkpoint checkpoint;
  env->save(checkpoint, "env");
  auto resumed = std::make_shared<TrackingTask>(f.model, f.motions, TrackingTaskConfig{});
  const auto resumed_env = f.env_for(resumed, 8);
  resumed_env->load(checkpoint, "env");
  EXPECT_EQ(resumed->config().held_out_clips, config.held_out_clips);
  EXPECT_EQ(resumed->config().perturbation, config.perturbation);
  // and a checkpoint without them (a run from before) clears them
  nn::Checkpoint plain;
  auto before = std::make_shared<TrackingTask>(f.model, f.motions, TrackingTaskConfig{});
  const auto before_env = f.env_for(before, 8);
  before_env->reset(1);
  before_env->save(plain, "env");
  resumed_env->load(plain, "env");
  EXPECT_TRUE(resumed->config().held_out_clips.empty());
  EXPECT_EQ(resumed->config().perturbation.share, 0.0);
}

}  // namespace
}  // namespace mpyr::rl
