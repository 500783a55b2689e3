// Trajectory files: per-frame world poses of every body of a few environments, with the geoms
// needed to draw them, plus (version 2) extra objects, scalar channels, labels and reference
// "ghost" poses. Versioned binary with a checksum; the layout is in docs/trajectory-format.md.
#pragma once

#include <array>
#include <cstdint>
#include <span>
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

// A shape that is not part of the skeleton (a target marker, a strike object), with its own
// world pose per frame and env. Size follows TrajectoryGeom (sphere r, capsule r + half length, box
// half sizes).
struct TrajectoryObject {
  std::string name;
  GeomType type = GeomType::Sphere;
  std::array<float, 3> size{};
  std::array<float, 4> rgba{1, 1, 1, 1};
  std::vector<float> poses;  // [frame][env][x y z qw qx qy qz]
};

// One named scalar per frame and env (reward, selected interface level, a latent coordinate).
struct TrajectoryChannel {
  std::string name;
  std::vector<float> values;  // [frame][env]
};

// Another set of body poses of the same skeleton (e.g. the motion clip a policy tracks), drawn as a
// ghost.
struct TrajectoryReference {
  std::string name;
  std::vector<float> poses;  // [frame][env][body][x y z qw qx qy qz], like Trajectory::poses
};

struct Trajectory {
  // Highest version written; write_trajectory emits version 1 when none of the version-2 parts is
  // used, so such files stay readable by version-1 readers.
  static constexpr std::uint32_t kVersion = 2;
  double frame_dt = 0.0;  // s between frames
  std::vector<std::string> body_name;
  std::vector<int> body_parent;
  std::vector<TrajectoryGeom> geoms;
  int env_count = 0;
  int frame_count = 0;
  std::vector<float> poses;  // [frame][env][body][x y z qw qx qy qz]

  // Version 2 parts; all optional.
  std::string label;                    // of the whole trajectory
  std::vector<std::string> env_labels;  // empty, or one per env
  std::vector<TrajectoryObject> objects;
  std::vector<TrajectoryChannel> channels;
  std::vector<TrajectoryReference> references;

  size_t body_count() const { return body_name.size(); }
  bool uses_version2() const {
    return !label.empty() || !env_labels.empty() || !objects.empty() || !channels.empty() ||
           !references.empty();
  }
  const float* pose(int frame, int env, int body) const {
    return poses.data() +
           ((static_cast<size_t>(frame) * env_count + env) * body_name.size() + body) * 7;
  }
  const float* reference_pose(int reference, int frame, int env, int body) const {
    return references[reference].poses.data() +
           ((static_cast<size_t>(frame) * env_count + env) * body_name.size() + body) * 7;
  }
  const float* object_pose(int object, int frame, int env) const {
    return objects[object].poses.data() + (static_cast<size_t>(frame) * env_count + env) * 7;
  }
  float channel_value(int channel, int frame, int env) const {
    return channels[channel].values[static_cast<size_t>(frame) * env_count + env];
  }
  // Index of the channel named `name`, or -1.
  int find_channel(const std::string& name) const;
};

// Checks that every array's size matches the counts; throws std::runtime_error naming `where`
// and the part that is inconsistent.
void validate_trajectory(const Trajectory& trajectory, const std::string& where);
// Writes atomically (temporary file, then rename). Throws std::runtime_error naming the path.
void write_trajectory(const Trajectory& trajectory, const std::string& path);
// Reads versions 1 and 2. Throws std::runtime_error naming the path and what is wrong (magic,
// version, size, checksum, the field being read).
Trajectory read_trajectory(const std::string& path);
// As read_trajectory, from bytes already in memory; `path` only names them in messages.
Trajectory parse_trajectory(const std::string& bytes, const std::string& path);

// Captures the first `env_count` environments of a batch once per call.
class TrajectoryRecorder {
 public:
  TrajectoryRecorder(const Model& model, int env_count, double frame_dt);
  template <class Real>
  void capture(const BatchState<Real>& state);
  // Appends this frame's value of channel `name` for every recorded env (created on first use;
  // call once per capture so the channel has one value per frame).
  void capture_channel(const std::string& name, std::span<const float> per_env);
  // Appends this frame's poses of reference track `name` (created on first use): env_count x
  // body_count x (x y z qw qx qy qz), world frame; call once per capture.
  void capture_reference(const std::string& name, std::span<const float> poses);
  // Appends this frame's poses of object `name` (created on first use with its shape; a later
  // call with another shape throws): env_count x (x y z qw qx qy qz), world frame; once per
  // capture.
  void capture_object(const std::string& name, GeomType type, std::array<float, 3> size,
                      std::array<float, 4> rgba, std::span<const float> poses);
  void set_label(std::string label) { trajectory_.label = std::move(label); }
  void set_env_labels(std::vector<std::string> labels) {
    trajectory_.env_labels = std::move(labels);
  }
  void write(const std::string& path) const { write_trajectory(trajectory_, path); }
  const Trajectory& trajectory() const { return trajectory_; }

 private:
  const Model& model_;
  TreeLayout layout_;
  Kinematics<double> kin_;
  Trajectory trajectory_;
};

}  // namespace mpyr::engine
