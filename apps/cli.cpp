// Option parsing and the command registry for mpyr.
#include "apps/cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace mpyr::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

std::string Args::command_line() const {
  std::string line = "mpyr " + command_;
  for (const std::string& w : words_) {
    const bool plain = !w.empty() && w.find_first_of(" \t\n'\"\\$`") == std::string::npos;
    line += plain ? " " + w : " '" + w + "'";
  }
  return line;
}

Args::Args(std::string command, std::vector<std::string> words) : command_(std::move(command)), words_(words) {
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w.size() > 2 && w.rfind("--", 0) == 0) {
      std::string name = w.substr(2);
      std::optional<std::string> value;
      const auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else if (i + 1 < words.size() && words[i + 1].rfind("--", 0) != 0) {
        value = words[++i];
      }
      if (options_.count(name)) throw UsageError(command_ + ": option --" + name + " given twice");
      options_[name] = value;
    } else {
      positional_.push_back(w);
    }
  }
}

bool Args::flag(const std::string& name) {
  auto it = options_.find(name);
  if (it == options_.end()) return false;
  consumed_[name] = true;
  if (it->second) {
    // `--flag value`: the value was a positional argument after all.
    positional_.push_back(*it->second);
    it->second.reset();
  }
  return true;
}

std::optional<std::string> Args::get_optional(const std::string& name) {
  auto it = options_.find(name);
  if (it == options_.end()) return std::nullopt;
  consumed_[name] = true;
  if (!it->second) throw UsageError(command_ + ": option --" + name + " expects a value");
  return it->second;
}

std::string Args::get_string(const std::string& name, const std::string& fallback) {
  auto v = get_optional(name);
  return v ? *v : fallback;
}

long Args::get_int(const std::string& name, long fallback, long min_value, long max_value) {
  auto v = get_optional(name);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (errno != 0 || end == v->c_str() || *end != '\0' || x < min_value || x > max_value) {
    std::ostringstream msg;
    msg << command_ << ": option --" << name << " expects an integer in [" << min_value << ", "
        << max_value << "], got '" << *v << "'";
    throw UsageError(msg.str());
  }
  return x;
}

double Args::get_double(const std::string& name, double fallback, double min_value, double max_value) {
  auto v = get_optional(name);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (errno != 0 || end == v->c_str() || *end != '\0' || !(x >= min_value && x <= max_value)) {
    std::ostringstream msg;
    msg << command_ << ": option --" << name << " expects a number in [" << min_value << ", "
        << max_value << "], got '" << *v << "'";
    throw UsageError(msg.str());
  }
  return x;
}

std::vector<double> Args::get_doubles(const std::string& name,
                                      const std::vector<double>& fallback) {
  auto v = get_optional(name);
  if (!v) return fallback;
  std::vector<double> values;
  size_t begin = 0;
  while (begin <= v->size()) {
    const size_t end = std::min(v->find(',', begin), v->size());
    const std::string item = v->substr(begin, end - begin);
    errno = 0;
    char* stop = nullptr;
    const double x = std::strtod(item.c_str(), &stop);
    if (item.empty() || errno != 0 || *stop != '\0')
      throw UsageError(command_ + ": option --" + name +
                       " expects comma-separated numbers, got '" + item + "' in '" + *v + "'");
    values.push_back(x);
    begin = end + 1;
  }
  return values;
}

std::string Args::get_choice(const std::string& name, const std::string& fallback,
                             const std::vector<std::string>& choices) {
  auto v = get_optional(name);
  if (!v) return fallback;
  for (const auto& c : choices)
    if (c == *v) return c;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw UsageError(command_ + ": option --" + name + " expects one of " + list + ", got '" + *v + "'");
}

void Args::finish(size_t min_positional, size_t max_positional) {
  for (const auto& [name, value] : options_) {
    if (!consumed_.count(name)) throw UsageError(command_ + ": unknown option --" + name);
  }
  if (positional_.size() < min_positional || positional_.size() > max_positional) {
    std::ostringstream msg;
    msg << command_ << ": expected ";
    if (min_positional == max_positional) msg << min_positional;
    else msg << min_positional << " to " << max_positional;
    msg << " positional argument(s), got " << positional_.size();
    throw UsageError(msg.str());
  }
}

}  // namespace mpyr::cli
