// The shared VAE step on a fixed minibatch: repeated steps fit the child targets, and with the
// action term the gradient reaches the trained decoder through the frozen D1 (the decoded actions
// approach their targets while D1's weights stay as they were).
#include "pyramid/vae_trainer.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "nn/random.hpp"

namespace mpyr::pyramid {
namespace {

constexpr int kProprio = 6, kBlocks = 8, kPhases = 5, kChildren = kBlocks * kPhases;

LevelSpec spec_of(int level) {
  LevelSpec spec;
  spec.level = level;
  spec.horizon = level == 1 ? 1 : 5;
  spec.phases = level == 1 ? 0 : kPhases;
  spec.latent_dim = 4;
  spec.output_dim = level == 1 ? 3 : 4;
  spec.proprio_dim = kProprio;
  return spec;
}

std::vector<float> normal(size_t count, uint64_t seed, double scale = 1.0) {
  nn::Random random(seed);
  std::vector<float> v(count);
  for (float& x : v) x = static_cast<float>(scale * random.normal());
  return v;
}

struct Batch {
  std::vector<float> inputs = normal(kBlocks * (kProprio + kReferenceColumns), 1);
  std::vector<float> noise = normal(kBlocks * 4, 2);
  std::vector<uint8_t> continues = std::vector<uint8_t>(kBlocks, 1);
  std::vector<int> block, phase;
  std::vector<float> proprio = normal(kChildren * kProprio, 3);
  std::vector<float> targets = normal(kChildren * 4, 4, 0.5);
  std::vector<float> action_targets = normal(kChildren * 3, 5, 0.3);
  Batch() {
    for (int c = 0; c < kChildren; ++c) {
      block.push_back(c / kPhases);
      phase.push_back(c % kPhases);
    }
  }
  VaeMinibatch view(bool with_actions) const {
    VaeMinibatch b;
    b.blocks = kBlocks;
    b.children = kChildren;
    b.encoder_inputs = inputs.data();
    b.noise = noise.data();
    b.continues = continues.data();
    b.child_block = block.data();
    b.child_proprio = proprio.data();
    b.child_phase = phase.data();
    b.targets = targets.data();
    if (with_actions) {
      b.action_proprio = proprio.data();
      b.action_targets = action_targets.data();
    }
    return b;
  }
};

TEST(VaeTrainer, FitsAFixedMinibatch) {
  LatentLevel level2(spec_of(2), LevelSizes{{16}, {16}, {32}});
  level2.init(1);
  VaeTrainer trainer(level2);
  const Batch batch;
  VaeWeights weights;
  weights.lr = 3e-3;
  weights.kl = 0.01;
  weights.ar1 = 0.005;
  const double first = trainer.step(batch.view(false), weights).reconstruction;
  double last = first;
  for (int i = 0; i < 150; ++i) last = trainer.step(batch.view(false), weights).reconstruction;
  EXPECT_LT(last, 0.5 * first) << first << " -> " << last;
}

TEST(VaeTrainer, ActionTermReachesTheTrainedDecoderThroughTheFrozenD1) {
  LatentLevel level1(spec_of(1), LevelSizes{{8}, {8}, {16}});
  level1.init(2);
  const std::vector<float> d1_before(level1.decoder().parameters().begin(),
                                     level1.decoder().parameters().end());
  LatentLevel level2(spec_of(2), LevelSizes{{16}, {16}, {32}});
  level2.init(1);
  VaeTrainer trainer(level2, &level1);
  Batch batch;
  {  // reachable action targets: what D1 gives for some latents on the children's s^p
    const std::vector<float> latents = normal(kChildren * 4, 6);
    std::vector<float> rows;
    for (int c = 0; c < kChildren; ++c) {
      rows.insert(rows.end(), latents.begin() + c * 4, latents.begin() + (c + 1) * 4);
      rows.insert(rows.end(), batch.proprio.begin() + c * kProprio,
                  batch.proprio.begin() + (c + 1) * kProprio);
    }
    const float* actions = level1.decoder().infer(rows.data(), kChildren);
    batch.action_targets.assign(actions, actions + kChildren * 3);
  }
  VaeWeights weights;
  weights.lr = 3e-3;
  weights.action = 10.0;  // dominant, so the decoded actions must follow it
  const double first = trainer.step(batch.view(true), weights).action;
  double last = first;
  for (int i = 0; i < 400; ++i) last = trainer.step(batch.view(true), weights).action;
  EXPECT_GT(first, 0.0);
  EXPECT_LT(last, 0.7 * first) << first << " -> " << last;
  // the control: the same steps with a negligible action weight leave the decoded actions far off
  LatentLevel control_level(spec_of(2), LevelSizes{{16}, {16}, {32}});
  control_level.init(1);
  VaeTrainer control(control_level, &level1);
  VaeWeights negligible = weights;
  negligible.action = 1e-9;
  double control_last = 0.0;
  for (int i = 0; i < 401; ++i) control_last = control.step(batch.view(true), negligible).action;
  EXPECT_GT(control_last, 1.3 * last) << "with the term " << last << ", without " << control_last;
  const std::vector<float> d1_after(level1.decoder().parameters().begin(),
                                    level1.decoder().parameters().end());
  EXPECT_EQ(d1_after, d1_before);                                   // frozen
  EXPECT_EQ(trainer.step(batch.view(false), weights).action, 0.0);  // no targets, no term
}

}  // namespace
}  // namespace mpyr::pyramid
