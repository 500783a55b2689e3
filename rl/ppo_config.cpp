// Reader and writer of the PPO config (TOML, rl/config_text.hpp).
#include "rl/ppo_config.hpp"

#include <sstream>

#include "rl/config_text.hpp"

namespace mpyr::rl {
namespace {

using namespace config_text;

const Setters<PpoConfig>& setters() {
  static const Setters<PpoConfig> table = {
      {"gamma", [](PpoConfig& c, const Value& v) { c.gamma = in_range(parse_double(v), 0, 1, "a discount"); }},
      {"lambda", [](PpoConfig& c, const Value& v) { c.lambda = in_range(parse_double(v), 0, 1, "a GAE lambda"); }},
      {"horizon", [](PpoConfig& c, const Value& v) { c.horizon = positive(parse_integer(v)); }},
      {"epochs", [](PpoConfig& c, const Value& v) { c.epochs = positive(parse_integer(v)); }},
      {"minibatch_size", [](PpoConfig& c, const Value& v) { c.minibatch_size = positive(parse_integer(v)); }},
      {"clip_ratio", [](PpoConfig& c, const Value& v) { c.loss.clip_ratio = in_range(parse_double(v), 0, 1, "a clip ratio"); }},
      {"clip_value", [](PpoConfig& c, const Value& v) { c.loss.clip_value = parse_bool(v); }},
      {"value_clip", [](PpoConfig& c, const Value& v) { c.loss.value_clip = in_range(parse_double(v), 0, 1e9, "a value clip"); }},
      {"value_coef", [](PpoConfig& c, const Value& v) { c.loss.value_coef = in_range(parse_double(v), 0, 1e9, "a coefficient"); }},
      {"entropy_coef", [](PpoConfig& c, const Value& v) { c.loss.entropy_coef = in_range(parse_double(v), -1e9, 1e9, "a coefficient"); }},
      {"actor_lr", [](PpoConfig& c, const Value& v) { c.actor_lr = nn::parse_schedule(schedule_text(v)); }},
      {"critic_lr", [](PpoConfig& c, const Value& v) { c.critic_lr = nn::parse_schedule(schedule_text(v)); }},
      {"desired_kl", [](PpoConfig& c, const Value& v) { c.desired_kl = in_range(parse_double(v), 0, 1e3, "a KL target"); }},
      {"max_grad_norm", [](PpoConfig& c, const Value& v) { c.max_grad_norm = in_range(parse_double(v), 0, 1e30, "a norm"); }},
      {"obs_clip", [](PpoConfig& c, const Value& v) { c.obs_clip = static_cast<float>(in_range(parse_double(v), 0, 1e30, "a clip")); }},
      {"log_std", [](PpoConfig& c, const Value& v) { c.log_std = in_range(parse_double(v), -20, 5, "a log-std"); }},
      {"actor_hidden", [](PpoConfig& c, const Value& v) { c.actor_hidden = parse_sizes(v); }},
      {"critic_hidden", [](PpoConfig& c, const Value& v) { c.critic_hidden = parse_sizes(v); }},
      {"imitation_coef", [](PpoConfig& c, const Value& v) { c.imitation_coef = nn::parse_schedule(schedule_text(v)); }},
      {"matmul_precision", [](PpoConfig& c, const Value& v) {
         const std::string& name = parse_string(v);
         if (name == "f32") c.matmul_precision = nn::MatmulPrecision::F32;
         else if (name == "bf16") c.matmul_precision = nn::MatmulPrecision::BF16;
         else throw std::invalid_argument("expected f32 or bf16, got " + v.written);
       }},
      {"selector_choices", [](PpoConfig& c, const Value& v) { c.selector_choices = static_cast<int>(in_range(static_cast<double>(parse_integer(v)), 0, 64, "a number of choices")); }},
      {"selector_hidden", [](PpoConfig& c, const Value& v) { c.selector_hidden = parse_sizes(v); }},
      {"option_cost", [](PpoConfig& c, const Value& v) { c.option_cost = in_range(parse_double(v), 0, 1e9, "a cost"); }},
      {"option_cost_gate", [](PpoConfig& c, const Value& v) { c.option_cost_gate = parse_double(v); }},
      {"option_cost_ramp", [](PpoConfig& c, const Value& v) { c.option_cost_ramp = in_range(parse_double(v), 0, 1, "a ramp step"); }},
      {"normalize_advantage", [](PpoConfig& c, const Value& v) { c.normalize_advantage = parse_bool(v); }},
      {"seed", [](PpoConfig& c, const Value& v) {
         const int64_t seed = parse_integer(v);
         if (seed < 0) throw std::invalid_argument("expected a non-negative seed");
         c.seed = static_cast<uint64_t>(seed);
       }},
  };
  return table;
}

}  // namespace

PpoConfig parse_ppo_config(const std::string& text, const std::string& name, PpoConfig config) {
  return config_text::parse<ConfigError>(text, name, setters(), std::move(config));
}

PpoConfig load_ppo_config(const std::string& path, PpoConfig defaults) {
  return parse_ppo_config(config_text::read_file<ConfigError>(path), path, std::move(defaults));
}

std::string to_string(const PpoConfig& c) {
  using namespace config_text;
  const auto num = config_text::number;
  std::ostringstream out;
  out << "gamma = " << num(c.gamma) << "\nlambda = " << num(c.lambda) << "\nhorizon = " << c.horizon
      << "\nepochs = " << c.epochs << "\nminibatch_size = " << c.minibatch_size
      << "\nclip_ratio = " << num(c.loss.clip_ratio) << "\nclip_value = " << (c.loss.clip_value ? "true" : "false")
      << "\nvalue_clip = " << num(c.loss.value_clip) << "\nvalue_coef = " << num(c.loss.value_coef)
      << "\nentropy_coef = " << num(c.loss.entropy_coef) << "\nactor_lr = " << schedule(nn::to_string(c.actor_lr))
      << "\ncritic_lr = " << schedule(nn::to_string(c.critic_lr)) << "\nmax_grad_norm = " << num(c.max_grad_norm)
      << "\ndesired_kl = " << num(c.desired_kl)
      << "\nobs_clip = " << num(c.obs_clip) << "\nlog_std = " << num(c.log_std)
      << "\nactor_hidden = " << sizes(c.actor_hidden) << "\ncritic_hidden = " << sizes(c.critic_hidden)
      << "\nnormalize_advantage = " << (c.normalize_advantage ? "true" : "false")
      << "\nimitation_coef = " << schedule(nn::to_string(c.imitation_coef))
      << "\nmatmul_precision = " << (c.matmul_precision == nn::MatmulPrecision::BF16 ? "\"bf16\"" : "\"f32\"")
      << "\nseed = " << c.seed << "\n";
  if (c.selector_choices > 0)
    out << "selector_choices = " << c.selector_choices << "\nselector_hidden = " << sizes(c.selector_hidden)
        << "\noption_cost = " << num(c.option_cost) << "\noption_cost_gate = " << num(c.option_cost_gate)
        << "\noption_cost_ramp = " << num(c.option_cost_ramp) << "\n";
  return out.str();
}

}  // namespace mpyr::rl
