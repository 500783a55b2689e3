// PPO hyper-parameters with defaults from the paper's appendix and PHC's published setup, and a
// TOML config file reader whose errors name the file, line and key.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "nn/gemm_bf16.hpp"
#include "nn/schedule.hpp"
#include "rl/ppo_loss.hpp"

namespace mpyr::rl {

struct PpoConfig {
  double gamma = 0.99;             // per simulator step (appendix)
  double lambda = 0.95;            // GAE (appendix)
  int horizon = 32;                // rollout steps per env (appendix, PHC)
  int epochs = 6;                  // PPO epochs per update (appendix, PHC mini-epochs)
  int minibatch_size = 16384;      // decisions per minibatch (PHC; the paper's downstream runs use 1024)
  PpoLossConfig loss;              // clip 0.2 (appendix), value and entropy coefficients (PHC)
  nn::Schedule actor_lr = nn::Schedule::constant(2e-5);   // per update step; PHC and appendix table
  nn::Schedule critic_lr = nn::Schedule::constant(2e-5);
  double max_grad_norm = 50.0;     // global over actor and critic (appendix)
  // Adaptive learning rate (rl_games' / legged_gym's "adaptive" schedule) when > 0: after every
  // minibatch step both rates are divided by 1.5 when its approx_kl exceeded 2 * desired_kl and
  // multiplied by 1.5 when it fell below desired_kl / 2, the factor kept in [0.01, 100] and
  // applied on top of actor_lr / critic_lr. Off (0) by default, as in PHC.
  double desired_kl = 0.0;
  float obs_clip = 5.0f;           // normalised observations clipped to [-5, 5] (appendix)
  double log_std = -2.9;           // fixed policy log-std (PHC teacher; -1.0 for latent interfaces)
  std::vector<int> actor_hidden = {2048, 1024, 512};   // appendix; SiLU
  std::vector<int> critic_hidden = {2048, 1024, 512};
  bool normalize_advantage = true;
  // GEMM precision of actor and critic (nn/gemm_bf16.hpp): f32, or bf16 operands with fp32
  // accumulation on CPUs with native bf16 matmul (AMX), about 3x faster updates; parameters,
  // gradients and Adam stay fp32. Deterministic either way.
  nn::MatmulPrecision matmul_precision = nn::MatmulPrecision::F32;
  // Weight of the auxiliary imitation loss (rl/imitation_loss.hpp) on the env's guide actions,
  // per update; 0 (the default) turns it off. Not in the paper: our teacher's warm start.
  nn::Schedule imitation_coef = nn::Schedule::constant(0.0);
  bool uses_imitation() const { return imitation_coef.start != 0.0 || imitation_coef.end != 0.0; }
  // Mixture of Interfaces (paper appendix): with selector_choices = K > 0 the policy also draws a
  // choice g in {0 .. K-1} from a categorical selector MLP (SiLU, selector_hidden) on the same
  // normalised observation; its action row is [K Gaussian blocks of equal width | g], only block g
  // taking effect (rl/gaussian_policy.hpp). The interface sets K; the keys below are written only
  // when it is set.
  int selector_choices = 0;
  std::vector<int> selector_hidden = {512, 256};  // the paper's MoI selector
  // Budgeted MoI: every decision's discounted reward sum r-bar_n is lowered by
  // option_cost * ramp (an option-boundary cost), ramp starting at 0 and growing by
  // option_cost_ramp after each rollout whose mean per-step reward exceeded option_cost_gate (up
  // to 1). The paper's settings are 0.02, 0.85, 0.1; off (0) by default. Logged rewards and
  // evaluations stay unpenalised.
  double option_cost = 0.0;
  double option_cost_gate = 0.85;
  double option_cost_ramp = 0.1;
  uint64_t seed = 0;
};

// Thrown for unreadable or invalid config text; what() is "<file>:<line>: <key>: <problem>".
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// TOML (rl/config_text.hpp): flat "key = value" lines, '#' comments. Keys are the field names
// above (loss fields without the "loss." prefix: clip_ratio, clip_value, value_clip, value_coef,
// entropy_coef); learning rates and imitation_coef are numbers or nn::parse_schedule's syntax in
// quotes ("linear:3e-4:0:1000"); hidden sizes are arrays ([256, 256]); matmul_precision is "f32"
// or "bf16". Unset keys keep their defaults; unknown keys, repeated keys and bad values are
// errors. Values are range-checked.
PpoConfig parse_ppo_config(const std::string& text, const std::string& name_for_messages,
                           PpoConfig defaults = {});
PpoConfig load_ppo_config(const std::string& path, PpoConfig defaults = {});
// The config as TOML, every key written (round-trips through parse_ppo_config).
std::string to_string(const PpoConfig& config);

}  // namespace mpyr::rl
