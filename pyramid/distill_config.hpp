// Settings of closed-loop distillation of a pyramid level, in the TOML config format
// (rl/config_text.hpp). Defaults are the paper's appendix and PULSE's where the paper is silent;
// our departures are set in configs/pyramid_level1.toml and listed in docs/pyramid.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nn/gemm_bf16.hpp"
#include "nn/schedule.hpp"
#include "pyramid/level_spec.hpp"
#include "rl/ppo_config.hpp"

namespace mpyr::pyramid {

struct DistillConfig {
  int level = 1;
  std::string profile = "compact";  // network sizes (pyramid/level_spec.hpp): compact | paper
  // Hidden sizes that replace the profile's where set (e.g. tiny networks for tests).
  std::vector<int> encoder_hidden, prior_hidden, decoder_hidden;
  int latent_dim = 32;  // appendix
  int horizon = 32;     // rollout steps per env and update (appendix)
  int epochs = 1;       // passes over a rollout per update (appendix; PULSE 6)
  // Rows per minibatch, a multiple of horizon: whole env sequences, so AR(1) pairs stay inside
  // one minibatch (PULSE 16384).
  int minibatch_size = 16384;
  nn::Schedule lr = nn::Schedule::constant(3e-5);  // Adam (appendix; PULSE 5e-4)
  // KL weight beta(t) over updates: 0.01 -> 0.001 for z1 (appendix; PULSE holds 0.01 for 2500
  // epochs and then goes linearly to 0.001 at 5000).
  nn::Schedule kl_weight = nn::Schedule::linear(0.01, 0.001, 5000);
  // Control-step offsets of the reference frames the level's encoder sees (levels 2, 3;
  // level 1 sees the next frame, {1}). Defaults by level in defaults_for().
  std::vector<int> goal_offsets = {1};
  // lambda_a of the appendix's action term for levels 2 and 3: the decoded latents through the
  // frozen decoders below (D1; or D2 at each step's phase, then D1) against the teacher's action
  // at each step (0: off, the latent reconstruction alone).
  double action_weight = 0.0;
  double ar1_weight = 0.005;                   // appendix
  double ar1_phi = 0.99;                       // appendix
  double max_grad_norm = 50.0;                 // PULSE (appendix: 50 for every policy)
  float obs_clip = 5.0f;                       // appendix
  double logvar_min = -5.0, logvar_max = 2.0;  // PULSE
  nn::MatmulPrecision matmul_precision = nn::MatmulPrecision::F32;
  uint64_t seed = 1;
};

// The level's network sizes: the profile's, with the config's overrides.
LevelSizes resolved_sizes(const DistillConfig& config);

// The defaults of one level: level 1 as above; level 2 KL 0.03 -> 0.01, goal "future single,
// horizon 5" read as the frame 5 steps ahead {5}; level 3 KL 0.04 -> 0.015, goal "future dense,
// horizon 5" read as 5 frames spread over its 10-step block {2, 4, 6, 8, 10}; rollouts of 30
// steps for levels 2 and 3 (a multiple of H_l, instead of 32).
DistillConfig defaults_for(int level);

DistillConfig parse_distill_config(const std::string& text, const std::string& name_for_messages,
                                   DistillConfig defaults = {});
DistillConfig load_distill_config(const std::string& path, DistillConfig defaults = {});
// Every key, round-tripping through parse_distill_config.
std::string to_string(const DistillConfig& config);

}  // namespace mpyr::pyramid
