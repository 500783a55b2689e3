// The optimisation step every level's distillation shares: one minibatch of the level's VAE
// objective (pyramid/distill_losses.hpp) with its gradients, global grad-norm clipping over
// encoder, prior and decoder, and Adam on each. A minibatch is blocks (one encoder and prior row
// each: a decision of the level) and their children (one decoder row each: a child decision or,
// at level 1, the step itself):
//   L = (1/C) sum_c ||D(z_block(c), s^p_c[, phase_c]) - target_c||_2 + beta (1/B) sum_b KL(q_b ||
//   p_b)
//       + w_ar (1/P) sum_(b continues b-1) ||mu_b - phi mu_(b-1)||_2,   z_b = mu_b + sigma_b eps_b
// and, optionally, lambda_a (1/A) sum_a ||D1(... D_(L-1)(z-hat, s^p_a, phase_a) ..., s^p_a) - a^T_a||_2
// through the frozen lower path (the appendix's generic loss scores decoded actions against the
// teacher): at level 2 one action row per child (z1-hat through D1), at level 3 one per control
// step of each child block (z2-hat through D2 at the step's phase, then D1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nn/adam.hpp"
#include "nn/checkpoint.hpp"
#include "nn/communicator.hpp"
#include "nn/rank_reduce.hpp"
#include "nn/tensor.hpp"
#include "pyramid/latent_level.hpp"

namespace mpyr::pyramid {

// Rows of one minibatch, every pointer row-major and contiguous. Blocks are env-major in time
// order, so that continues[b] != 0 says block b - 1 is the previous decision of b's episode.
struct VaeMinibatch {
  int blocks = 0;
  int children = 0;
  const float* encoder_inputs = nullptr;  // [blocks, encoder_input], normalised; s^p first
  const float* noise = nullptr;           // [blocks, latent]: eps of the rollout's sample
  const uint8_t* continues = nullptr;     // [blocks]
  const int* child_block = nullptr;  // [children]: block of each child; null: child i of block i
  // [children, proprio_dim] normalised s^p at each child; null: the block's (its encoder input)
  const float* child_proprio = nullptr;
  const int* child_phase = nullptr;  // [children], for levels with phases
  const float* targets = nullptr;    // [children, output_dim]
  // The appendix's action term: action rows, each a control step under one child, its decoded
  // output through the frozen path on the step's s^p against the teacher's action there.
  // action_parent null: row i is child i (level 2, whose children are the steps).
  int action_rows = 0;                     // with action_parent
  const int* action_parent = nullptr;      // [action_rows]: the child of each row
  const int* action_phase = nullptr;       // [rows]: the step's phase in D2's block (level 3)
  const float* action_proprio1 = nullptr;  // [rows, proprio_dim] by level 1's statistics
  const float* action_proprio2 = nullptr;  // [rows, proprio_dim] by level 2's (level 3)
  const float* action_targets = nullptr;   // [rows, action_dim], or null: no action term
};

struct VaeWeights {
  double lr = 0.0, kl = 0.0, ar1 = 0.0, ar1_phi = 0.99, max_grad_norm = 50.0;
  double action = 0.0;  // lambda_a of the action term
};

struct VaeStepTerms {
  double reconstruction = 0.0, kl = 0.0, ar1 = 0.0, grad_norm = 0.0;
  double action = 0.0;  // mean ||decoded action - a^T||_2 over the action rows (0 without the term)
};

class VaeTrainer {
 public:
  // frozen_path: the frozen levels whose decoders map the trained level's output to actions, for
  // the action term, from the level just below down to level 1 ({level 1} under level 2,
  // {level 2, level 1} under level 3); empty without it.
  // communicator: the ranks of a data-parallel run (docs/distributed.md). Each rank's step() gets its own
  // rows of one minibatch (possibly none); the means divide by the whole minibatch's blocks,
  // children and pairs, and the gradients and terms are summed over ranks in rank order before
  // clipping and Adam, so the level stays the same on every rank. Every rank calls step().
  explicit VaeTrainer(LatentLevel& level, std::vector<LatentLevel*> frozen_path = {},
                      nn::Communicator& communicator = nn::single_process());
  VaeStepTerms step(const VaeMinibatch& batch, const VaeWeights& weights);

  // Adam moments as <prefix>.encoder_adam, .prior_adam, .decoder_adam.
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix);

 private:
  // The loss terms and gradients of this rank's rows, the means over all_* rows (encoder.
  // prior and decoder gradients overwritten).
  VaeStepTerms gradients(const VaeMinibatch& batch, const VaeWeights& weights, int all_blocks,
                         int all_children, int all_pairs, int all_action_rows);
  // The action term's loss, and its gradient added to d_out_ (the trained decoder's output).
  double action_term(const VaeMinibatch& batch, const float* decoded, double weight, int all_action_rows);

  LatentLevel& level_;
  std::vector<LatentLevel*> frozen_path_;
  nn::RankReducer reducer_;
  nn::Adam<float> encoder_adam_, prior_adam_, decoder_adam_;
  nn::Tensor<float> prior_in_, mean_q_, log_std_q_, mean_p_, log_std_p_, z_, decoder_in_, d_out_,
      d_decoder_in_, d_z_, d_mean_q_, d_log_std_q_, d_mean_p_, d_log_std_p_, d_heads_q_, d_heads_p_;
  std::vector<nn::Tensor<float>> path_in_, path_d_in_, path_d_out_;  // per frozen decoder
  std::vector<float> kl_, d_kl_;
};

}  // namespace mpyr::pyramid
