// TOML configs through toml++: the parse, the flat-table check, typed values with the text of
// their line, and the reading of the old "key = value" text kept in older run directories.
#include "rl/config_text.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace mpyr::rl::config_text {

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::string float_text(double value) {
  std::string text = number(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // 4.0, not 4 (nan, inf kept)
  return text;
}

const char* type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

Value to_value(const toml::node& node, const std::string& where) {
  Value value;
  switch (node.type()) {
    case toml::node_type::integer:
      value.kind = Value::Kind::Integer;
      value.integer = node.as_integer()->get();
      value.written = std::to_string(value.integer);
      break;
    case toml::node_type::floating_point:
      value.kind = Value::Kind::Float;
      value.floating = node.as_floating_point()->get();
      value.written = float_text(value.floating);
      break;
    case toml::node_type::boolean:
      value.kind = Value::Kind::Boolean;
      value.boolean = node.as_boolean()->get();
      value.written = value.boolean ? "true" : "false";
      break;
    case toml::node_type::string:
      value.kind = Value::Kind::String;
      value.text = node.as_string()->get();
      value.written = quoted(value.text);
      break;
    case toml::node_type::array: {
      value.kind = Value::Kind::Array;
      value.written = "[";
      for (const toml::node& item : *node.as_array()) {
        value.items.push_back(to_value(item, where));
        if (value.items.size() > 1) value.written += ", ";
        value.written += value.items.back().written;
      }
      value.written += "]";
      break;
    }
    default: {
      std::string message = where;
      message += "expected a number, a string, a boolean or an array, found ";
      message += type_name(node.type());
      if (node.type() == toml::node_type::table)
        message += " (configs are flat: no [sections] or dotted keys)";
      throw std::runtime_error(message);
    }
  }
  return value;
}

// "convert it with `python3 scripts/cfg_to_toml.py OLD > NEW.toml` (...)"; NEW is OLD's stem for
// a .cfg, else NEW.toml itself (the script must not write over its input).
std::string how_to_convert(const std::string& name) {
  std::string target = "NEW.toml";
  if (ends_with(name, ".cfg")) target = name.substr(0, name.size() - 4) + ".toml";
  std::string text = "convert it with `python3 scripts/cfg_to_toml.py ";
  text += name;
  text += " > ";
  text += target;
  text +=
      "` (strings such as bf16 or linear:1:0:150 become quoted, sizes 256,256 become [256, 256]; "
      "docs/configs.md)";
  return text;
}

// Quotes or brackets outside comments: old files never hold them, so a file with them is TOML
// with a mistake rather than old text.
bool has_toml_syntax(const std::string& text) {
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    if (line.substr(0, line.find('#')).find_first_of("\"[") != std::string::npos) return true;
  return false;
}

toml::table parse_toml(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    std::string message = name;
    message += ":";
    message += std::to_string(error.source().begin.line);
    message += ": ";
    message += error.description();
    toml::table legacy;
    bool reads_as_legacy = false;
    try {
      legacy = toml::parse(legacy_to_toml(text), name);
      reads_as_legacy = true;
    } catch (const toml::parse_error&) {
    }
    if (reads_as_legacy && ends_with(name, ".txt"))
      return legacy;  // a stored copy from before TOML
    if (reads_as_legacy && !has_toml_syntax(text)) {
      message += " (if this is an old key = value config, not TOML: ";
      message += how_to_convert(name);
      message += ")";
    }
    throw std::runtime_error(message);
  }
}

}  // namespace

std::vector<Entry> read_entries(const std::string& text, const std::string& name) {
  const toml::table table = parse_toml(text, name);
  std::vector<Entry> entries;
  for (auto&& [key, node] : table) {
    Entry entry;
    entry.key = std::string(key.str());
    entry.line = static_cast<long>(key.source().begin.line);
    std::string where = name;
    where += ":";
    where += std::to_string(entry.line);
    where += ": ";
    where += entry.key;
    where += ": ";
    entry.value = to_value(node, where);
    entries.push_back(std::move(entry));
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.line < b.line; });
  return entries;
}

std::string legacy_to_toml(const std::string& text) {
  std::istringstream stream(text);
  std::string line, out;
  while (std::getline(stream, line)) {
    const std::string content = trim(line.substr(0, line.find('#')));
    const auto equals = content.find('=');
    if (content.empty() || equals == std::string::npos) {
      out += content + "\n";  // blank, or not key = value: TOML reports it on the same line
      continue;
    }
    const std::string key = trim(content.substr(0, equals));
    const std::string value = trim(content.substr(equals + 1));
    std::string written;
    bool scalar = false;
    try {
      const toml::table one = toml::parse("v = " + value);
      const toml::node* node = one.get("v");
      scalar = node != nullptr && (node->is_number() || node->is_boolean());
    } catch (const toml::parse_error&) {
    }
    bool list = value.find(',') != std::string::npos;
    for (const char c : value)
      if (!std::isdigit(static_cast<unsigned char>(c)) && c != ',' && c != ' ' && c != '-')
        list = false;
    if (scalar) {
      written = value;
    } else if (list) {
      written = "[";
      std::istringstream items(value);
      std::string item;
      for (bool first = true; std::getline(items, item, ','); first = false) {
        if (!first) written += ", ";
        written += trim(item);
      }
      written += "]";
    } else {
      written = quoted(value);
    }
    out += key + " = " + written + "\n";
  }
  return out;
}

double parse_double(const Value& value) {
  if (value.kind == Value::Kind::Float) return value.floating;
  if (value.kind == Value::Kind::Integer) return static_cast<double>(value.integer);
  throw std::invalid_argument("expected a number, got " + value.written);
}

int64_t parse_integer(const Value& value) {
  if (value.kind == Value::Kind::Integer) return value.integer;
  throw std::invalid_argument("expected an integer, got " + value.written);
}

bool parse_bool(const Value& value) {
  if (value.kind == Value::Kind::Boolean) return value.boolean;
  throw std::invalid_argument("expected true or false, got " + value.written);
}

const std::string& parse_string(const Value& value) {
  if (value.kind == Value::Kind::String) return value.text;
  throw std::invalid_argument("expected a quoted string, got " + value.written);
}

std::vector<int> parse_sizes(const Value& value) {
  if (value.kind == Value::Kind::Integer) return {positive(value.integer)};
  if (value.kind != Value::Kind::Array || value.items.empty())
    throw std::invalid_argument("expected an array of sizes such as [256, 256], got " +
                                value.written);
  std::vector<int> out;
  for (const Value& item : value.items) {
    if (item.kind != Value::Kind::Integer || item.integer <= 0)
      throw std::invalid_argument("expected sizes > 0 such as [256, 256], got " + value.written);
    out.push_back(positive(item.integer));
  }
  return out;
}

std::string schedule_text(const Value& value) {
  if (value.kind == Value::Kind::Float || value.kind == Value::Kind::Integer) return value.written;
  if (value.kind == Value::Kind::String) return value.text;
  throw std::invalid_argument(
      "expected a number or a schedule such as \"linear:3e-4:0:1000\", got " + value.written);
}

std::string sizes(const std::vector<int>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(values[i]);
  }
  return out + "]";
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string schedule(const std::string& schedule_text) {
  return schedule_text.find(':') == std::string::npos ? schedule_text : quoted(schedule_text);
}

std::string old_format_refusal(const std::string& path) {
  if (!ends_with(path, ".cfg")) return "";
  std::string text = path;
  text += ": an old key = value config (.cfg); configs are TOML files now: ";
  text += how_to_convert(path);
  return text;
}

}  // namespace mpyr::rl::config_text
