// Reference frames to trajectory body poses.
#include "humanoid/trajectory_poses.hpp"

#include <stdexcept>
#include <string>

namespace mpyr::humanoid {

void trajectory_poses(const engine::Model& model, const HingeLayout& layout, const MotionFrameBatch& frames, int envs,
                      std::span<float> out) {
  const size_t nbody = model.nbody();
  if (out.size() != static_cast<size_t>(envs) * nbody * 7 || envs > frames.num_envs) {
    throw std::invalid_argument("trajectory_poses: output holds " + std::to_string(out.size()) + " floats, expected " +
                                std::to_string(static_cast<size_t>(envs) * nbody * 7));
  }
  for (int e = 0; e < envs; ++e) {
    float* env_out = out.data() + static_cast<size_t>(e) * nbody * 7;
    for (size_t b = 0; b < nbody; ++b) {
      float* p = env_out + b * 7;
      p[0] = p[1] = p[2] = 0.0f;
      p[3] = 1.0f;
      p[4] = p[5] = p[6] = 0.0f;
    }
    for (int j = 0; j < kSmplJointCount; ++j) {
      float* p = env_out + static_cast<size_t>(layout.body[static_cast<size_t>(j)]) * 7;
      for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(frames.at(frames.body_position, 3 * j + k, e));
      for (int k = 0; k < 4; ++k) p[3 + k] = static_cast<float>(frames.at(frames.body_rotation, 4 * j + k, e));
    }
  }
}

}  // namespace mpyr::humanoid
