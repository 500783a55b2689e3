// Trajectory files: per-frame world poses of every body of a few environments, with the geoms
// needed to draw them. Versioned binary with a checksum; the layout is in docs/trajectory-format.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/batch_state.hpp"
#include "engine/kinematics.hpp"

namespace mpyr::engine {

struct TrajectoryGeom {
  std::string name;
  int body = 0;
  GeomType type = GeomType::Sphere;
  std::array<float, 3> size{}, pos{};
  std::array<float, 4> quat{1, 0, 0, 0}, rgba{1, 1, 1, 1};
};

struct Trajectory {
  static constexpr std::uint32_t kVersion = 1;
  double frame_dt = 0.0;  // s between frames
  std::vector<std::string> body_name;
  std::vector<int> body_parent;
  std::vector<TrajectoryGeom> geoms;
  int env_count = 0;
  int frame_count = 0;
  std::vector<float> poses;  // [frame][env][body][x y z qw qx qy qz]

  const float* pose(int frame, int env, int body) const {
    return poses.data() + ((static_cast<size_t>(frame) * env_count + env) * body_name.size() + body) * 7;
  }
};

// Writes atomically (temporary file, then rename). Throws std::runtime_error naming the path.
void write_trajectory(const Trajectory& trajectory, const std::string& path);
// Throws std::runtime_error naming the path and what is wrong (magic, version, size, checksum).
Trajectory read_trajectory(const std::string& path);

// Captures the first `env_count` environments of a batch once per call.
class TrajectoryRecorder {
 public:
  TrajectoryRecorder(const Model& model, int env_count, double frame_dt);
  template <class Real>
  void capture(const BatchState<Real>& state);
  void write(const std::string& path) const { write_trajectory(trajectory_, path); }
  const Trajectory& trajectory() const { return trajectory_; }

 private:
  const Model& model_;
  TreeLayout layout_;
  Kinematics<double> kin_;
  Trajectory trajectory_;
};

}  // namespace mpyr::engine
