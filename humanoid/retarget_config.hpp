// How a BVH skeleton maps onto the SMPL humanoid: joint-name mapping, units, axes, root scale and
// frame range. Built in for the CMU skeleton; a small text file (docs/motion-data.md) overrides it.
#pragma once

#include <array>
#include <string>

#include "humanoid/grounding.hpp"
#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

struct RetargetConfig {
  // Source joint driving each SMPL joint (index = SMPL joint); empty = not driven (keeps its rest
  // rotation relative to its parent). The Pelvis must be mapped.
  std::array<std::string, kSmplJointCount> source_joint;
  double unit_scale = 0.01;   // metres per source file unit
  Vec3 up{0, 1, 0};           // the source's up direction (a signed coordinate axis)
  Vec3 forward{0, 0, 1};      // the direction the source faces at rest (all rotations zero)
  // Scale of the root trajectory. <= 0 means automatic: the humanoid's leg length over the
  // source's (in metres), so strides fit the humanoid's legs and feet do not skate.
  double root_scale = 0.0;
  int first_frame = 0;        // frames before it are dropped (CMU frame 0 is a rest pose)
  bool recentre = true;       // move the first kept frame's root above the world origin (x = y = 0)
  // Set the root height of each frame so the humanoid's lowest foot point is as high as the
  // source's (scaled): contacts stay contacts and flights stay flights although the humanoid's
  // thigh/shin proportions differ from the subject's.
  bool match_feet = true;
  Grounding ground = Grounding::Plane;  // how the feet are put on the floor z = 0
};

RetargetConfig cmu_retarget_config();

// Reads a config file: lines "<key> <value>", '#' starts a comment. Keys: unit_scale, up_axis and
// forward_axis ([+-]x, y or z), root_scale (number or auto), first_frame, recentre and match_feet (true/false), ground
// (plane, lowest or off),
// clear_map, and "map <SMPL joint> <source joint name, rest of line>" ("-" unmaps). Starts from
// `base`. Errors are MotionFileErrors with file and line.
RetargetConfig parse_retarget_config(const std::string& text, const std::string& source_name,
                                     const RetargetConfig& base = cmu_retarget_config());
RetargetConfig load_retarget_config(const std::string& path, const RetargetConfig& base = cmu_retarget_config());

}  // namespace mpyr::humanoid
