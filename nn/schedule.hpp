// Learning-rate and coefficient schedules over update steps: constant, linear, exponential
// (geometric, for the KL annealing 0.01 -> 0.001 of the appendix) and cosine, each holding its
// end value after `steps`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mpyr::nn {

struct Schedule {
  enum class Kind { Constant, Linear, Exponential, Cosine };
  Kind kind = Kind::Constant;
  double start = 0.0;
  double end = 0.0;
  int64_t steps = 1;

  static Schedule constant(double value) { return {Kind::Constant, value, value, 1}; }
  static Schedule linear(double start, double end, int64_t steps) {
    return {Kind::Linear, start, end, steps};
  }
  static Schedule exponential(double start, double end, int64_t steps) {
    return {Kind::Exponential, start, end, steps};
  }
  static Schedule cosine(double start, double end, int64_t steps) {
    return {Kind::Cosine, start, end, steps};
  }

  double value(int64_t step) const;
};

// Parses "0.001", "linear:0.01:0.001:5000", "exp:0.04:0.015:5000" or "cosine:...". Errors name
// the text and what was expected.
Schedule parse_schedule(std::string_view text);
std::string to_string(const Schedule& schedule);

}  // namespace mpyr::nn
