// Reader and writer of the PPO key = value config format.
#include "rl/ppo_config.hpp"

#include <charconv>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace mpyr::rl {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

double parse_double(const std::string& value) {
  double out = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), out);
  if (ec != std::errc() || end != value.data() + value.size())
    throw std::invalid_argument("expected a number, got \"" + value + "\"");
  return out;
}

int64_t parse_integer(const std::string& value) {
  int64_t out = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), out);
  if (ec != std::errc() || end != value.data() + value.size())
    throw std::invalid_argument("expected an integer, got \"" + value + "\"");
  return out;
}

bool parse_bool(const std::string& value) {
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  throw std::invalid_argument("expected true or false, got \"" + value + "\"");
}

std::vector<int> parse_sizes(const std::string& value) {
  std::vector<int> sizes;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const int64_t size = parse_integer(trim(item));
    if (size <= 0) throw std::invalid_argument("hidden sizes must be > 0, got " + std::to_string(size));
    sizes.push_back(static_cast<int>(size));
  }
  if (sizes.empty()) throw std::invalid_argument("expected comma-separated sizes such as \"256,256\"");
  return sizes;
}

double in_range(double value, double low, double high, const char* what) {
  if (!(value >= low && value <= high)) {
    std::ostringstream message;
    message << "expected " << what << " in [" << low << ", " << high << "], got " << value;
    throw std::invalid_argument(message.str());
  }
  return value;
}

int positive(int64_t value) {
  if (value <= 0 || value > (1 << 30)) throw std::invalid_argument("expected a positive integer, got " + std::to_string(value));
  return static_cast<int>(value);
}

std::string join(const std::vector<int>& sizes) {
  std::string out;
  for (size_t i = 0; i < sizes.size(); ++i) {
    if (i) out.push_back(',');
    out.append(std::to_string(sizes[i]));
  }
  return out;
}

using Setter = std::function<void(PpoConfig&, const std::string&)>;

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"gamma", [](PpoConfig& c, const std::string& v) { c.gamma = in_range(parse_double(v), 0, 1, "a discount"); }},
      {"lambda", [](PpoConfig& c, const std::string& v) { c.lambda = in_range(parse_double(v), 0, 1, "a GAE lambda"); }},
      {"horizon", [](PpoConfig& c, const std::string& v) { c.horizon = positive(parse_integer(v)); }},
      {"epochs", [](PpoConfig& c, const std::string& v) { c.epochs = positive(parse_integer(v)); }},
      {"minibatch_size", [](PpoConfig& c, const std::string& v) { c.minibatch_size = positive(parse_integer(v)); }},
      {"clip_ratio", [](PpoConfig& c, const std::string& v) { c.loss.clip_ratio = in_range(parse_double(v), 0, 1, "a clip ratio"); }},
      {"clip_value", [](PpoConfig& c, const std::string& v) { c.loss.clip_value = parse_bool(v); }},
      {"value_clip", [](PpoConfig& c, const std::string& v) { c.loss.value_clip = in_range(parse_double(v), 0, 1e9, "a value clip"); }},
      {"value_coef", [](PpoConfig& c, const std::string& v) { c.loss.value_coef = in_range(parse_double(v), 0, 1e9, "a coefficient"); }},
      {"entropy_coef", [](PpoConfig& c, const std::string& v) { c.loss.entropy_coef = in_range(parse_double(v), -1e9, 1e9, "a coefficient"); }},
      {"actor_lr", [](PpoConfig& c, const std::string& v) { c.actor_lr = nn::parse_schedule(v); }},
      {"critic_lr", [](PpoConfig& c, const std::string& v) { c.critic_lr = nn::parse_schedule(v); }},
      {"desired_kl", [](PpoConfig& c, const std::string& v) { c.desired_kl = in_range(parse_double(v), 0, 1e3, "a KL target"); }},
      {"max_grad_norm", [](PpoConfig& c, const std::string& v) { c.max_grad_norm = in_range(parse_double(v), 0, 1e30, "a norm"); }},
      {"obs_clip", [](PpoConfig& c, const std::string& v) { c.obs_clip = static_cast<float>(in_range(parse_double(v), 0, 1e30, "a clip")); }},
      {"log_std", [](PpoConfig& c, const std::string& v) { c.log_std = in_range(parse_double(v), -20, 5, "a log-std"); }},
      {"actor_hidden", [](PpoConfig& c, const std::string& v) { c.actor_hidden = parse_sizes(v); }},
      {"critic_hidden", [](PpoConfig& c, const std::string& v) { c.critic_hidden = parse_sizes(v); }},
      {"imitation_coef", [](PpoConfig& c, const std::string& v) { c.imitation_coef = nn::parse_schedule(v); }},
      {"matmul_precision", [](PpoConfig& c, const std::string& v) {
         if (v == "f32") c.matmul_precision = nn::MatmulPrecision::F32;
         else if (v == "bf16") c.matmul_precision = nn::MatmulPrecision::BF16;
         else throw std::invalid_argument("expected f32 or bf16, got \"" + v + "\"");
       }},
      {"normalize_advantage", [](PpoConfig& c, const std::string& v) { c.normalize_advantage = parse_bool(v); }},
      {"seed", [](PpoConfig& c, const std::string& v) {
         const int64_t seed = parse_integer(v);
         if (seed < 0) throw std::invalid_argument("expected a non-negative seed");
         c.seed = static_cast<uint64_t>(seed);
       }},
  };
  return table;
}

}  // namespace

PpoConfig parse_ppo_config(const std::string& text, const std::string& name, PpoConfig config) {
  std::istringstream stream(text);
  std::string line;
  std::set<std::string> seen;
  for (int number = 1; std::getline(stream, line); ++number) {
    const std::string where = name + ":" + std::to_string(number) + ": ";
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    const auto equals = content.find('=');
    if (equals == std::string::npos) throw ConfigError(where + "expected \"key = value\", got \"" + content + "\"");
    const std::string key = trim(content.substr(0, equals));
    const std::string value = trim(content.substr(equals + 1));
    const auto setter = setters().find(key);
    if (setter == setters().end()) {
      std::string known;
      for (const auto& entry : setters()) {
        if (!known.empty()) known.append(", ");
        known.append(entry.first);
      }
      throw ConfigError(where + key + ": unknown key (known: " + known + ")");
    }
    if (!seen.insert(key).second) throw ConfigError(where + key + ": set twice");
    try {
      setter->second(config, value);
    } catch (const std::exception& error) {
      throw ConfigError(where + key + ": " + error.what());
    }
  }
  return config;
}

PpoConfig load_ppo_config(const std::string& path, PpoConfig defaults) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path + ":0: cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return parse_ppo_config(text.str(), path, std::move(defaults));
}

std::string to_string(const PpoConfig& c) {
  // shortest text that reads back to the same double (0.99, not 0.98999999999999999)
  auto num = [](double value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return std::string(text, result.ptr);
  };
  std::ostringstream out;
  out << "gamma = " << num(c.gamma) << "\nlambda = " << num(c.lambda) << "\nhorizon = " << c.horizon
      << "\nepochs = " << c.epochs << "\nminibatch_size = " << c.minibatch_size
      << "\nclip_ratio = " << num(c.loss.clip_ratio) << "\nclip_value = " << (c.loss.clip_value ? "true" : "false")
      << "\nvalue_clip = " << num(c.loss.value_clip) << "\nvalue_coef = " << num(c.loss.value_coef)
      << "\nentropy_coef = " << num(c.loss.entropy_coef) << "\nactor_lr = " << nn::to_string(c.actor_lr)
      << "\ncritic_lr = " << nn::to_string(c.critic_lr) << "\nmax_grad_norm = " << num(c.max_grad_norm)
      << "\ndesired_kl = " << num(c.desired_kl)
      << "\nobs_clip = " << num(c.obs_clip) << "\nlog_std = " << num(c.log_std)
      << "\nactor_hidden = " << join(c.actor_hidden) << "\ncritic_hidden = " << join(c.critic_hidden)
      << "\nnormalize_advantage = " << (c.normalize_advantage ? "true" : "false")
      << "\nimitation_coef = " << nn::to_string(c.imitation_coef)
      << "\nmatmul_precision = " << (c.matmul_precision == nn::MatmulPrecision::BF16 ? "bf16" : "f32")
      << "\nseed = " << c.seed << "\n";
  return out.str();
}

}  // namespace mpyr::rl
