// One reference clip of the SMPL humanoid as the motion library stores it: frames at a fixed rate,
// each the free root's pose and the 69 unwrapped hinge angles. Everything else (body frames,
// velocities) is derived from these through the engine's kinematics when a library is built.
#pragma once

#include <string>
#include <vector>

#include "humanoid/hinge_layout.hpp"

namespace mpyr::humanoid {

struct MotionClip {
  std::string name;    // e.g. "07_01"
  std::string source;  // file it was imported from
  double fps = 30.0;   // frames per second
  double weight = 1.0; // relative probability of being sampled (> 0)
  int frame_count = 0;
  std::vector<double> root_position;  // frame_count x 3: Pelvis origin, world (Z up), m
  std::vector<double> root_rotation;  // frame_count x 4: Pelvis frame in the world, (w, x, y, z)
  std::vector<double> hinge_angle;    // frame_count x 69: rad, unwrapped across frames

  double duration() const { return frame_count > 1 ? (frame_count - 1) / fps : 0.0; }  // s
};

struct MotionSet {
  std::vector<MotionClip> clips;
};

}  // namespace mpyr::humanoid
