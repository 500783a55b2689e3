// The key = value config format shared by every learner's config (PPO, distillation): one
// "key = value" per line, '#' starts a comment, blank lines skipped; unknown keys, repeated keys
// and bad values are errors naming "<file>:<line>: <key>: <problem>". Value parsers and writers
// below.
#pragma once

#include <charconv>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpyr::rl::config_text {

inline std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

inline double parse_double(const std::string& value) {
  double out = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), out);
  if (ec != std::errc() || end != value.data() + value.size())
    throw std::invalid_argument("expected a number, got \"" + value + "\"");
  return out;
}

inline int64_t parse_integer(const std::string& value) {
  int64_t out = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), out);
  if (ec != std::errc() || end != value.data() + value.size())
    throw std::invalid_argument("expected an integer, got \"" + value + "\"");
  return out;
}

inline bool parse_bool(const std::string& value) {
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  throw std::invalid_argument("expected true or false, got \"" + value + "\"");
}

inline std::vector<int> parse_sizes(const std::string& value) {
  std::vector<int> sizes;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const int64_t size = parse_integer(trim(item));
    if (size <= 0)
      throw std::invalid_argument("hidden sizes must be > 0, got " + std::to_string(size));
    sizes.push_back(static_cast<int>(size));
  }
  if (sizes.empty())
    throw std::invalid_argument("expected comma-separated sizes such as \"256,256\"");
  return sizes;
}

inline double in_range(double value, double low, double high, const char* what) {
  if (!(value >= low && value <= high)) {
    std::ostringstream message;
    message << "expected " << what << " in [" << low << ", " << high << "], got " << value;
    throw std::invalid_argument(message.str());
  }
  return value;
}

inline int positive(int64_t value) {
  if (value <= 0 || value > (1 << 30))
    throw std::invalid_argument("expected a positive integer, got " + std::to_string(value));
  return static_cast<int>(value);
}

inline std::string join(const std::vector<int>& sizes) {
  std::string out;
  for (size_t i = 0; i < sizes.size(); ++i) {
    if (i) out.push_back(',');
    out.append(std::to_string(sizes[i]));
  }
  return out;
}

// Shortest text that reads back to the same double (0.99, not 0.98999999999999999).
inline std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

template <class Config>
using Setters = std::map<std::string, std::function<void(Config&, const std::string&)>>;

// Applies the lines of `text` to `config`; Error is the exception type thrown (what() as above).
template <class Error, class Config>
Config parse(const std::string& text, const std::string& name, const Setters<Config>& setters,
             Config config) {
  std::istringstream stream(text);
  std::string line;
  std::set<std::string> seen;
  for (int line_number = 1; std::getline(stream, line); ++line_number) {
    const std::string where = name + ":" + std::to_string(line_number) + ": ";
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    const auto equals = content.find('=');
    if (equals == std::string::npos)
      throw Error(where + "expected \"key = value\", got \"" + content + "\"");
    const std::string key = trim(content.substr(0, equals));
    const std::string value = trim(content.substr(equals + 1));
    const auto setter = setters.find(key);
    if (setter == setters.end()) {
      std::string known;
      for (const auto& entry : setters) {
        if (!known.empty()) known.append(", ");
        known.append(entry.first);
      }
      throw Error(where + key + ": unknown key (known: " + known + ")");
    }
    if (!seen.insert(key).second) throw Error(where + key + ": set twice");
    try {
      setter->second(config, value);
    } catch (const std::exception& error) {
      throw Error(where + key + ": " + error.what());
    }
  }
  return config;
}

// The whole file as text; Error names the path when it cannot be read.
template <class Error>
std::string read_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw Error(path + ":0: cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace mpyr::rl::config_text
