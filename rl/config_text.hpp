// The config format shared by every learner's config (PPO, distillation, a task run's choice):
// flat TOML, one `key = value` per line, read with toml++ (Debian's libtomlplusplus-dev):
// numbers, booleans, quoted strings ("bf16", "linear:1:0:150") and arrays of sizes ([256, 256]);
// '#' starts a comment. Unknown keys, tables and bad values are errors naming
// "<file>:<line>: <key>: <problem>"; TOML syntax errors (a key set twice among them) name
// "<file>:<line>: " and toml++'s description.
//
// The files a run or an export stores next to its checkpoint (config.txt, task.txt,
// level<L>.config.txt) were written, before the configs became TOML, in the old "key = value"
// text (unquoted strings, sizes as 256,256). A name ending in ".txt" whose text is not TOML but
// reads as that old format is converted line by line (same line numbers) and read, so older run
// directories resume and committed exports load. Any other old-format text is refused with a
// message saying how to convert it (scripts/cfg_to_toml.py), and so is every *.cfg file.
#pragma once

#include <charconv>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpyr::rl::config_text {

// One value of a config file, as TOML typed it.
struct Value {
  enum class Kind { Integer, Float, Boolean, String, Array };
  Kind kind = Kind::String;
  int64_t integer = 0;
  double floating = 0.0;
  bool boolean = false;
  std::string text;           // the string of a String
  std::vector<Value> items;   // the elements of an Array
  std::string written;        // the value as TOML writes it, for messages: 3, 0.5, "bf16", [1, 2]
};

// A config's entries in file order: key, line and value. Throws std::runtime_error with the
// whole message ("<name>:<line>: ...") for syntax errors, tables, old-format text (see above).
struct Entry {
  std::string key;
  long line = 0;
  Value value;
};
std::vector<Entry> read_entries(const std::string& text, const std::string& name);

// The old "key = value" text as TOML, line by line: true/false and TOML numbers stay, "1,2,3"
// becomes [1, 2, 3], anything else a quoted string; comments are dropped.
std::string legacy_to_toml(const std::string& text);

// Value readers; each throws std::invalid_argument "expected ..., got <written>".
double parse_double(const Value& value);    // an integer or a float
int64_t parse_integer(const Value& value);  // an integer
bool parse_bool(const Value& value);        // true or false
const std::string& parse_string(const Value& value);
std::vector<int> parse_sizes(const Value& value);  // [256, 256] (a single integer is one size)
// A schedule's text (nn::parse_schedule's syntax) from a number (a constant) or a string.
std::string schedule_text(const Value& value);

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

// Writers of TOML values: [256, 256], a quoted string, a schedule (a bare number when constant).
std::string sizes(const std::vector<int>& sizes);
std::string quoted(const std::string& text);
std::string schedule(const std::string& schedule_text);

// Shortest text that reads back to the same double (0.99, not 0.98999999999999999).
inline std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

template <class Config>
using Setters = std::map<std::string, std::function<void(Config&, const Value&)>>;

// Applies the entries of `text` to `config`; Error is the exception type thrown (what() as above).
template <class Error, class Config>
Config parse(const std::string& text, const std::string& name, const Setters<Config>& setters, Config config) {
  std::vector<Entry> entries;
  try {
    entries = read_entries(text, name);
  } catch (const std::runtime_error& error) {
    throw Error(error.what());
  }
  for (const Entry& entry : entries) {
    std::string where = name;
    where += ":";
    where += std::to_string(entry.line);
    where += ": ";
    where += entry.key;
    where += ": ";
    const auto setter = setters.find(entry.key);
    if (setter == setters.end()) {
      std::string known;
      for (const auto& item : setters) {
        if (!known.empty()) known.append(", ");
        known.append(item.first);
      }
      throw Error(where + "unknown key (known: " + known + ")");
    }
    try {
      setter->second(config, entry.value);
    } catch (const std::exception& error) {
      throw Error(where + error.what());
    }
  }
  return config;
}

// The refusal of an old-format *.cfg file, saying how to convert it; empty for other names.
std::string old_format_refusal(const std::string& path);

// The whole file as text; Error names the path when it cannot be read or is an old *.cfg.
template <class Error>
std::string read_file(const std::string& path) {
  if (const std::string refusal = old_format_refusal(path); !refusal.empty()) throw Error(refusal);
  std::ifstream file(path);
  if (!file) throw Error(path + ":0: cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace mpyr::rl::config_text
