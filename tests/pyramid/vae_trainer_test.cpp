// The shared VAE step on a fixed minibatch: repeated steps fit the child targets, and with the
// action term the gradient reaches the trained decoder through the frozen path (D1 under level 2;
// D2 at each step's phase, then D1, under level 3): the decoded actions approach their targets
// while the frozen decoders' weights stay as they were.
#include "pyramid/vae_trainer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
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
      b.action_proprio1 = proprio.data();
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
  VaeTrainer trainer(level2, {&level1});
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
  VaeTrainer control(control_level, {&level1});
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

// Level 3 over frozen levels 2 and 1: each z2 child's 5 steps are action rows (D2 at the step's
// phase on the level-2 s^p, then D1 on the level-1 s^p).
TEST(VaeTrainer, ActionTermReachesLevelThreeThroughTheFrozenD2AndD1) {
  constexpr int kChildren3 = kBlocks * 2, kRows = kChildren3 * kPhases;
  LatentLevel level1(spec_of(1), LevelSizes{{8}, {8}, {16}});
  level1.init(2);
  LatentLevel level2(spec_of(2), LevelSizes{{16}, {16}, {32}});
  level2.init(3);
  LevelSpec spec3 = spec_of(2);
  spec3.level = 3;
  spec3.horizon = 10;
  spec3.phases = 2;
  const std::vector<float> d1_before(level1.decoder().parameters().begin(), level1.decoder().parameters().end());
  const std::vector<float> d2_before(level2.decoder().parameters().begin(), level2.decoder().parameters().end());

  std::vector<int> child_block, child_phase, parent, phase;
  for (int c = 0; c < kChildren3; ++c) {
    child_block.push_back(c / 2);
    child_phase.push_back(c % 2);
  }
  for (int r = 0; r < kRows; ++r) {
    parent.push_back(r / kPhases);
    phase.push_back(r % kPhases);
  }
  const std::vector<float> inputs = normal(kBlocks * (kProprio + kReferenceColumns), 1);
  const std::vector<float> noise = normal(kBlocks * 4, 2);
  const std::vector<uint8_t> continues(kBlocks, 1);
  const std::vector<float> child_proprio = normal(kChildren3 * kProprio, 3);
  const std::vector<float> child_targets = normal(kChildren3 * 4, 4, 0.5);
  const std::vector<float> proprio1 = normal(kRows * kProprio, 7), proprio2 = normal(kRows * kProprio, 8);
  std::vector<float> action_targets;
  {  // reachable: D1(D2(z2, s2, phase), s1) for some z2 per child
    const std::vector<float> z2 = normal(kChildren3 * 4, 6, 3.0);
    std::vector<float> rows2;
    for (int r = 0; r < kRows; ++r) {
      rows2.insert(rows2.end(), z2.begin() + parent[r] * 4, z2.begin() + (parent[r] + 1) * 4);
      rows2.insert(rows2.end(), proprio2.begin() + r * kProprio, proprio2.begin() + (r + 1) * kProprio);
      for (int j = 0; j < kPhases; ++j) rows2.push_back(j == phase[r] ? 1.0f : 0.0f);
    }
    const float* z1 = level2.decoder().infer(rows2.data(), kRows);
    std::vector<float> rows1;
    for (int r = 0; r < kRows; ++r) {
      rows1.insert(rows1.end(), z1 + r * 4, z1 + (r + 1) * 4);
      rows1.insert(rows1.end(), proprio1.begin() + r * kProprio, proprio1.begin() + (r + 1) * kProprio);
    }
    const float* actions = level1.decoder().infer(rows1.data(), kRows);
    action_targets.assign(actions, actions + kRows * 3);
  }
  VaeMinibatch batch;
  batch.blocks = kBlocks;
  batch.children = kChildren3;
  batch.encoder_inputs = inputs.data();
  batch.noise = noise.data();
  batch.continues = continues.data();
  batch.child_block = child_block.data();
  batch.child_proprio = child_proprio.data();
  batch.child_phase = child_phase.data();
  batch.targets = child_targets.data();
  batch.action_rows = kRows;
  batch.action_parent = parent.data();
  batch.action_phase = phase.data();
  batch.action_proprio1 = proprio1.data();
  batch.action_proprio2 = proprio2.data();
  batch.action_targets = action_targets.data();

  VaeWeights weights;
  weights.lr = 3e-3;
  weights.action = 10.0;
  auto run = [&](double action_weight, int steps) {
    LatentLevel level3(spec3, LevelSizes{{16}, {16}, {32}});
    level3.init(1);
    VaeTrainer trainer(level3, {&level2, &level1});
    VaeWeights w = weights;
    w.action = action_weight;
    std::vector<double> action;
    for (int i = 0; i < steps; ++i) action.push_back(trainer.step(batch, w).action);
    return action;
  };
  // the untrained path moves little with z2 (the start's error is small), so the term needs a large
  // weight to dominate the reconstruction pull here
  const std::vector<double> with = run(1e4, 401), control = run(1e-9, 401);
  std::printf("level-3 action term: %.5f -> %.5f with the term, %.5f without\n", with.front(), with.back(),
              control.back());
  EXPECT_GT(with.front(), 0.0);
  // measured (AMD EPYC): 0.031 -> 0.0038 with the term, 0.033 without; bounds with a margin of 2.5
  EXPECT_LT(with.back(), 0.3 * with.front()) << with.front() << " -> " << with.back();
  EXPECT_GT(control.back(), 3.0 * with.back()) << "with the term " << with.back() << ", without " << control.back();
  EXPECT_EQ(std::vector<float>(level1.decoder().parameters().begin(), level1.decoder().parameters().end()), d1_before);
  EXPECT_EQ(std::vector<float>(level2.decoder().parameters().begin(), level2.decoder().parameters().end()), d2_before);
  // a path that is not levels 2..1 is refused
  LatentLevel level3(spec3, LevelSizes{{16}, {16}, {32}});
  level3.init(1);
  VaeTrainer short_path(level3, {&level2});
  EXPECT_THROW(short_path.step(batch, weights), std::logic_error);
}

}  // namespace
}  // namespace mpyr::pyramid
