// Reader and writer of the distillation config (TOML, rl/config_text.hpp).
#include "pyramid/distill_config.hpp"

#include "pyramid/level_spec.hpp"
#include "rl/config_text.hpp"

namespace mpyr::pyramid {
namespace {

using namespace rl::config_text;

nn::MatmulPrecision parse_precision(const Value& v) {
  const std::string& name = parse_string(v);
  if (name == "f32") return nn::MatmulPrecision::F32;
  if (name == "bf16") return nn::MatmulPrecision::BF16;
  throw std::invalid_argument("expected f32 or bf16, got " + v.written);
}

const Setters<DistillConfig>& setters() {
  static const Setters<DistillConfig> table = {
      {"level",
       [](DistillConfig& c, const Value& v) {
         c.level = static_cast<int>(in_range(parse_integer(v), 1, 3, "a level"));
       }},
      {"profile",
       [](DistillConfig& c, const Value& v) {
         level_sizes(parse_string(v), 1);  // throws for an unknown profile
         c.profile = parse_string(v);
       }},
      {"encoder_hidden",
       [](DistillConfig& c, const Value& v) { c.encoder_hidden = parse_sizes(v); }},
      {"prior_hidden",
       [](DistillConfig& c, const Value& v) { c.prior_hidden = parse_sizes(v); }},
      {"decoder_hidden",
       [](DistillConfig& c, const Value& v) { c.decoder_hidden = parse_sizes(v); }},
      {"latent_dim",
       [](DistillConfig& c, const Value& v) { c.latent_dim = positive(parse_integer(v)); }},
      {"horizon",
       [](DistillConfig& c, const Value& v) { c.horizon = positive(parse_integer(v)); }},
      {"epochs",
       [](DistillConfig& c, const Value& v) { c.epochs = positive(parse_integer(v)); }},
      {"minibatch_size",
       [](DistillConfig& c, const Value& v) {
         c.minibatch_size = positive(parse_integer(v));
       }},
      {"lr", [](DistillConfig& c, const Value& v) { c.lr = nn::parse_schedule(schedule_text(v)); }},
      {"kl_weight",
       [](DistillConfig& c, const Value& v) { c.kl_weight = nn::parse_schedule(schedule_text(v)); }},
      {"goal_offsets",
       [](DistillConfig& c, const Value& v) { c.goal_offsets = parse_sizes(v); }},
      {"action_weight",
       [](DistillConfig& c, const Value& v) {
         c.action_weight = in_range(parse_double(v), 0, 1e6, "a weight");
       }},
      {"ar1_weight",
       [](DistillConfig& c, const Value& v) {
         c.ar1_weight = in_range(parse_double(v), 0, 1e6, "a weight");
       }},
      {"ar1_phi",
       [](DistillConfig& c, const Value& v) {
         c.ar1_phi = in_range(parse_double(v), -1, 1, "an AR(1) coefficient");
       }},
      {"max_grad_norm",
       [](DistillConfig& c, const Value& v) {
         c.max_grad_norm = in_range(parse_double(v), 0, 1e30, "a norm");
       }},
      {"obs_clip",
       [](DistillConfig& c, const Value& v) {
         c.obs_clip = static_cast<float>(in_range(parse_double(v), 0, 1e30, "a clip"));
       }},
      {"logvar_min",
       [](DistillConfig& c, const Value& v) {
         c.logvar_min = in_range(parse_double(v), -30, 30, "a log-variance");
       }},
      {"logvar_max",
       [](DistillConfig& c, const Value& v) {
         c.logvar_max = in_range(parse_double(v), -30, 30, "a log-variance");
       }},
      {"matmul_precision",
       [](DistillConfig& c, const Value& v) { c.matmul_precision = parse_precision(v); }},
      {"seed",
       [](DistillConfig& c, const Value& v) {
         const int64_t seed = parse_integer(v);
         if (seed < 0) throw std::invalid_argument("expected a non-negative seed");
         c.seed = static_cast<uint64_t>(seed);
       }},
  };
  return table;
}

}  // namespace

DistillConfig defaults_for(int level) {
  DistillConfig config;
  config.level = level;
  if (level == 2) {
    config.kl_weight = nn::Schedule::linear(0.03, 0.01, 5000);
    config.goal_offsets = {5};
    config.horizon = 30;
  } else if (level == 3) {
    config.kl_weight = nn::Schedule::linear(0.04, 0.015, 5000);
    config.goal_offsets = {2, 4, 6, 8, 10};
    config.horizon = 30;
  }
  if (level > 1) config.minibatch_size = 960;  // 32 envs of 30 steps
  return config;
}

LevelSizes resolved_sizes(const DistillConfig& config) {
  LevelSizes sizes = level_sizes(config.profile, config.level);
  if (!config.encoder_hidden.empty()) sizes.encoder = config.encoder_hidden;
  if (!config.prior_hidden.empty()) sizes.prior = config.prior_hidden;
  if (!config.decoder_hidden.empty()) sizes.decoder = config.decoder_hidden;
  return sizes;
}

DistillConfig parse_distill_config(const std::string& text, const std::string& name,
                                   DistillConfig defaults) {
  DistillConfig config = parse<rl::ConfigError>(text, name, setters(), std::move(defaults));
  if (config.minibatch_size % config.horizon != 0)
    throw rl::ConfigError(name + ": minibatch_size: " + std::to_string(config.minibatch_size) +
                          " is not a multiple of horizon " + std::to_string(config.horizon) +
                          " (minibatches hold whole env sequences)");
  if (config.level == 1 && config.goal_offsets != std::vector<int>{1})
    throw rl::ConfigError(name +
                          ": goal_offsets: level 1 reads the next frame (1), the teacher's goal");
  const int horizons[4] = {0, 1, 5, 10};
  if (config.horizon % horizons[config.level] != 0)
    throw rl::ConfigError(name + ": horizon: " + std::to_string(config.horizon) +
                          " is not a multiple of level " + std::to_string(config.level) +
                          "'s block of " + std::to_string(horizons[config.level]) + " steps");
  if (config.action_weight > 0.0 && config.level < 2)
    throw rl::ConfigError(
        name + ": action_weight: the action term is for levels 2 and 3 (through the frozen decoders "
               "below them); level 1 reconstructs the teacher's actions already");
  if (config.logvar_min >= config.logvar_max)
    throw rl::ConfigError(name + ": logvar_min: must be below logvar_max");
  return config;
}

DistillConfig load_distill_config(const std::string& path, DistillConfig defaults) {
  return parse_distill_config(read_file<rl::ConfigError>(path), path, std::move(defaults));
}

std::string to_string(const DistillConfig& c) {
  std::ostringstream out;
  const LevelSizes sizes = resolved_sizes(c);  // written out, so a run's config.txt shows them
  out << "level = " << c.level << "\nprofile = " << quoted(c.profile)
      << "\nencoder_hidden = " << rl::config_text::sizes(sizes.encoder)
      << "\nprior_hidden = " << rl::config_text::sizes(sizes.prior)
      << "\ndecoder_hidden = " << rl::config_text::sizes(sizes.decoder) << "\nlatent_dim = " << c.latent_dim
      << "\nhorizon = " << c.horizon << "\nepochs = " << c.epochs
      << "\nminibatch_size = " << c.minibatch_size << "\nlr = " << schedule(nn::to_string(c.lr))
      << "\nkl_weight = " << schedule(nn::to_string(c.kl_weight))
      << "\ngoal_offsets = " << rl::config_text::sizes(c.goal_offsets)
      << "\naction_weight = " << number(c.action_weight)
      << "\nar1_weight = " << number(c.ar1_weight) << "\nar1_phi = " << number(c.ar1_phi)
      << "\nmax_grad_norm = " << number(c.max_grad_norm) << "\nobs_clip = " << number(c.obs_clip)
      << "\nlogvar_min = " << number(c.logvar_min) << "\nlogvar_max = " << number(c.logvar_max)
      << "\nmatmul_precision = "
      << (c.matmul_precision == nn::MatmulPrecision::BF16 ? "\"bf16\"" : "\"f32\"") << "\nseed = " << c.seed
      << "\n";
  return out.str();
}

}  // namespace mpyr::pyramid
