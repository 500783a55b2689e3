// Schedule evaluation and its text form (used by configs and run directories).
#include "nn/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mpyr::nn {

double Schedule::value(int64_t step) const {
  const double progress =
      steps <= 0 ? 1.0
                 : std::clamp(static_cast<double>(step) / static_cast<double>(steps), 0.0, 1.0);
  switch (kind) {
    case Kind::Constant:
      return start;
    case Kind::Linear:
      return start + (end - start) * progress;
    case Kind::Exponential:
      return start * std::pow(end / start, progress);
    case Kind::Cosine:
      return end + (start - end) * 0.5 * (1.0 + std::cos(std::numbers::pi * progress));
  }
  return start;
}

namespace {

double parse_number(std::string_view field, std::string_view text) {
  std::string copy(field);
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(copy, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != copy.size())
    throw std::invalid_argument("schedule '" + std::string(text) + "': '" + copy +
                                "' is not a number");
  return value;
}

}  // namespace

Schedule parse_schedule(std::string_view text) {
  std::vector<std::string_view> fields;
  size_t begin = 0;
  while (true) {
    const size_t colon = text.find(':', begin);
    fields.push_back(text.substr(begin, colon == std::string_view::npos ? colon : colon - begin));
    if (colon == std::string_view::npos) break;
    begin = colon + 1;
  }
  if (fields.size() == 1) return Schedule::constant(parse_number(fields[0], text));
  if (fields.size() != 4)
    throw std::invalid_argument("schedule '" + std::string(text) +
                                "': expected VALUE or KIND:START:END:STEPS with KIND one of "
                                "linear, exp, cosine");
  const double start = parse_number(fields[1], text), end = parse_number(fields[2], text);
  const double steps = parse_number(fields[3], text);
  if (steps < 1 || steps != std::floor(steps))
    throw std::invalid_argument("schedule '" + std::string(text) +
                                "': STEPS must be a positive integer");
  const int64_t step_count = static_cast<int64_t>(steps);
  if (fields[0] == "linear") return Schedule::linear(start, end, step_count);
  if (fields[0] == "cosine") return Schedule::cosine(start, end, step_count);
  if (fields[0] == "exp") {
    if (start <= 0 || end <= 0)
      throw std::invalid_argument("schedule '" + std::string(text) +
                                  "': exp needs positive START and END");
    return Schedule::exponential(start, end, step_count);
  }
  throw std::invalid_argument("schedule '" + std::string(text) + "': unknown kind '" +
                              std::string(fields[0]) + "', expected linear, exp or cosine");
}

std::string to_string(const Schedule& schedule) {
  std::ostringstream out;
  out.precision(17);
  switch (schedule.kind) {
    case Schedule::Kind::Constant:
      out << schedule.start;
      return out.str();
    case Schedule::Kind::Linear:
      out << "linear:";
      break;
    case Schedule::Kind::Exponential:
      out << "exp:";
      break;
    case Schedule::Kind::Cosine:
      out << "cosine:";
      break;
  }
  out << schedule.start << ":" << schedule.end << ":" << schedule.steps;
  return out.str();
}

}  // namespace mpyr::nn
