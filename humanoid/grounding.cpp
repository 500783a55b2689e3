// Floor fitting: least squares of the per-frame lowest foot height against the root's horizontal
// position, refit on the points at or below the plane until it hugs the lower envelope (frames
// with both feet in the air lie above it and drop out).
#include "humanoid/grounding.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "humanoid/retarget.hpp"

namespace mpyr::humanoid {

Vec3 ground_motion(RetargetedMotion& motion, const SmplSkeleton& skeleton, Grounding mode) {
  if (mode == Grounding::Off || motion.frame_count == 0) return {0, 0, 0};
  const auto n = static_cast<std::size_t>(motion.frame_count);
  std::vector<double> height(n);
  for (std::size_t t = 0; t < n; ++t) height[t] = lowest_foot_height(skeleton, motion.pose(skeleton, static_cast<int>(t)));

  Vec3 slope{0, 0, 0};
  if (mode == Grounding::Plane && n >= 3) {
    double mean_x = 0, mean_y = 0;
    for (const Vec3& p : motion.root_position) {
      mean_x += p[0] / static_cast<double>(n);
      mean_y += p[1] / static_cast<double>(n);
    }
    std::vector<bool> used(n, true);
    double a = 0, b = 0, c = 0;
    for (int iteration = 0; iteration < 12; ++iteration) {
      // Normal equations of h = a + b x + c y with a ridge on the slopes: a clip that barely moves
      // sideways gives no evidence of a slope, and (0.1 m)^2 per frame keeps it near zero then.
      double s[3][3] = {}, r[3] = {};
      double count = 0;
      for (std::size_t t = 0; t < n; ++t) {
        if (!used[t]) continue;
        const double v[3] = {1.0, motion.root_position[t][0] - mean_x, motion.root_position[t][1] - mean_y};
        for (int i = 0; i < 3; ++i) {
          r[i] += v[i] * height[t];
          for (int k = 0; k < 3; ++k) s[i][k] += v[i] * v[k];
        }
        count += 1;
      }
      if (count < 3) break;
      s[1][1] += 0.01 * count;
      s[2][2] += 0.01 * count;
      // 3x3 solve by Cramer's rule; the ridge keeps the matrix well conditioned.
      const auto det = [](const double m[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      };
      const double d = det(s);
      if (!(std::fabs(d) > 0)) break;
      double solution[3];
      for (int col = 0; col < 3; ++col) {
        double m[3][3];
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) m[i][k] = k == col ? r[i] : s[i][k];
        solution[col] = det(m) / d;
      }
      a = solution[0];
      b = solution[1];
      c = solution[2];
      for (std::size_t t = 0; t < n; ++t)
        used[t] = height[t] - (a + b * (motion.root_position[t][0] - mean_x) + c * (motion.root_position[t][1] - mean_y)) <= 0.01;
    }
    // A real floor is near level; a steeper fit means the feet were not resting on one plane.
    const double gradient = std::hypot(b, c);
    if (gradient > 0.1) {
      b *= 0.1 / gradient;
      c *= 0.1 / gradient;
    }
    slope = {b, c, 0};
    for (std::size_t t = 0; t < n; ++t) {
      const double floor = b * (motion.root_position[t][0] - mean_x) + c * (motion.root_position[t][1] - mean_y);
      motion.root_position[t][2] -= floor;
      height[t] -= floor;
    }
  }
  const double lowest = *std::min_element(height.begin(), height.end());
  for (Vec3& p : motion.root_position) p[2] -= lowest;
  return slope;
}

}  // namespace mpyr::humanoid
