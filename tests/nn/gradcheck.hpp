// Central finite differences in double for the gradient tests: the reference every analytic
// backward pass is checked against.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace mpyr::nn::test {

// Relative error; the floor only matters for gradients below 1e-6, where double rounding of a
// loss of order one (about 1e-16 / h) would otherwise dominate.
inline double relative_error(double analytic, double numeric) {
  const double scale = std::max({std::abs(analytic), std::abs(numeric), 1e-6});
  return std::abs(analytic - numeric) / scale;
}

// d loss / d value by the fourth-order central stencil (truncation O(h^4), so h can be large
// enough that rounding stays near 1e-11); value is restored afterwards.
inline double numeric_derivative(double& value, const std::function<double()>& loss,
                                 double h = 1e-5) {
  const double saved = value;
  auto at = [&](double offset) {
    value = saved + offset;
    return loss();
  };
  const double result = (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12.0 * h);
  value = saved;
  return result;
}

// Checks analytic[i] against finite differences of loss() over values[i] for every index.
inline void expect_gradient(double* values, const double* analytic, int count,
                            const std::function<double()>& loss, const std::string& what,
                            double tolerance = 1e-6) {
  for (int i = 0; i < count; ++i) {
    const double numeric = numeric_derivative(values[i], loss);
    EXPECT_LT(relative_error(analytic[i], numeric), tolerance)
        << what << "[" << i << "]: analytic " << analytic[i] << " numeric " << numeric;
  }
}

}  // namespace mpyr::nn::test
