// Mapping from policy actions in [-1, 1] to PD targets of the humanoid's hinges, PHC-style: each
// body's three hinges share one scale, min(1.2 * max |range limit| over the body's hinges, pi),
// around an offset of zero (the rest pose), so an action of 0 holds the rest pose.
#pragma once

#include <vector>

#include "engine/model.hpp"

namespace mpyr::rl {

struct PdActionMap {
  std::vector<double> offset;  // per actuator (rad)
  std::vector<double> scale;   // per actuator (rad per unit action)
  std::vector<double> inverse_scale;  // 1 / scale

  static PdActionMap from_model(const engine::Model& model, double scale_factor = 1.0);
  int size() const { return static_cast<int>(scale.size()); }
  // target[u] = offset[u] + scale[u] * clamp(action[u], -1, 1)
  double target(int actuator, float action) const;
  // Rows of size() targets to the actions in [-1, 1] whose targets are closest to them (the
  // inverse of target() inside the range, clamped outside it).
  void actions_for(const float* targets, int rows, float* actions) const;
};

}  // namespace mpyr::rl
