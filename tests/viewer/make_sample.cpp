// Turns a recorded version-1 trajectory into a version-2 sample for the viewer tests: adds a
// reference ghost (frame 0 held, 0.8 m ahead), a moving target marker, two channels and labels.
#include <cmath>
#include <cstdio>
#include <exception>

#include "engine/trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_sample IN.traj OUT.traj\n");
    return 2;
  }
  try {
    using namespace mpyr::engine;
    Trajectory t = read_trajectory(argv[1]);
    const size_t per_frame = static_cast<size_t>(t.env_count) * t.body_count() * 7;
    TrajectoryReference held{"frame 0 held", {}};
    TrajectoryObject target{"target", GeomType::Sphere, {0.08f, 0, 0}, {1.0f, 0.8f, 0.0f, 1}, {}};
    TrajectoryChannel height{"root height", {}}, phase{"phase", {}};
    for (int f = 0; f < t.frame_count; ++f) {
      for (size_t i = 0; i < per_frame; ++i) held.poses.push_back(t.poses[i] + (i % 7 == 0 ? 0.8f : 0.0f));
      for (int e = 0; e < t.env_count; ++e) {
        for (float v : {1.0f, static_cast<float>(std::sin(0.1 * f)), 1.0f, 1.0f, 0.0f, 0.0f, 0.0f}) target.poses.push_back(v);
        height.values.push_back(t.pose(f, e, 1)[2]);
        phase.values.push_back(static_cast<float>(std::cos(0.05 * f + e)));
      }
    }
    t.references.push_back(std::move(held));
    t.objects.push_back(std::move(target));
    t.channels = {height, phase};
    t.label = "viewer test sample";
    for (int e = 0; e < t.env_count; ++e) t.env_labels.push_back("env " + std::to_string(e));
    write_trajectory(t, argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_sample: %s\n", e.what());
    return 1;
  }
  return 0;
}
