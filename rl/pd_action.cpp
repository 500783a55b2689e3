// PD action scaling from the joint ranges.
#include "rl/pd_action.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mpyr::rl {

PdActionMap PdActionMap::from_model(const engine::Model& model, double scale_factor) {
  PdActionMap map;
  const int nu = model.nu();
  map.offset.assign(nu, 0.0);
  map.scale.assign(nu, 0.0);
  // largest |limit| among the hinges of each body
  std::vector<double> body_extent(model.nbody(), 0.0);
  for (int u = 0; u < nu; ++u) {
    const int j = model.actuator_joint[u];
    const double extent = model.joint_limited[j]
                              ? std::max(std::fabs(model.joint_range[j][0]), std::fabs(model.joint_range[j][1]))
                              : std::numbers::pi;
    body_extent[model.joint_body[j]] = std::max(body_extent[model.joint_body[j]], extent);
  }
  for (int u = 0; u < nu; ++u) {
    const int j = model.actuator_joint[u];
    map.offset[u] = model.qpos0[model.joint_qpos_adr[j]];
    map.scale[u] = scale_factor * std::min(1.2 * body_extent[model.joint_body[j]], std::numbers::pi);
  }
  map.inverse_scale.resize(nu);
  for (int u = 0; u < nu; ++u) map.inverse_scale[u] = 1.0 / map.scale[u];
  return map;
}

double PdActionMap::target(int actuator, float action) const {
  const double a = std::clamp(static_cast<double>(action), -1.0, 1.0);
  return offset[actuator] + scale[actuator] * a;
}

void PdActionMap::actions_for(const float* targets, int rows, float* actions) const {
  const int nu = size();
  const double* off = offset.data();
  const double* inv = inverse_scale.data();
  for (int r = 0; r < rows; ++r) {
    const float* t = targets + static_cast<size_t>(r) * nu;
    float* a = actions + static_cast<size_t>(r) * nu;
    for (int u = 0; u < nu; ++u) a[u] = static_cast<float>(std::clamp((t[u] - off[u]) * inv[u], -1.0, 1.0));
  }
}

}  // namespace mpyr::rl
