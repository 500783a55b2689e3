// Clip quality report of a motion library clip: foot contacts and how well they hold (height,
// skating), ground penetration of any collision shape, hinge angles outside the MJCF ranges, bone
// lengths against the humanoid's, and frame-to-frame rotation jumps. Definitions in docs/motion-data.md ("Quality report").
#pragma once

#include <string>

#include "humanoid/foot_contact.hpp"
#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

struct ClipQuality {
  std::string name;
  int frames = 0;
  double duration = 0.0;  // s
  // Foot-frames (frames x 2 feet) in contact by detect_foot_contacts' rule on the library frames.
  double contact_fraction = 0.0;
  double contact_height_max = 0.0;  // m: highest lowest-foot-point over the contact foot-frames
  double contact_height_p95 = 0.0;  // m
  double contact_within_2cm = 1.0;  // fraction of contact foot-frames with the foot within 2 cm
  // Skating: horizontal speed (slower of ankle and toe origin) over the contact foot-frames. The
  // contact rule caps it at max_speed; the mean says how much stance feet slide below that.
  double skate_mean = 0.0;  // m/s
  double skate_p95 = 0.0;   // m/s
  double lowest_point = 0.0;  // m: lowest point of any collision shape over the clip (< 0: penetration)
  int lowest_frame = 0;
  std::string lowest_body;  // SMPL body holding that point
  double range_violation_fraction = 0.0;  // of frames x 69 hinge angles outside their range
  double range_violation_max = 0.0;       // rad beyond the range, worst hinge-frame
  std::string range_violation_worst;      // joint name of that hinge ("" when none)
  double bone_length_error_max = 0.0;     // m: | |p_child - p_parent| - |rest offset| |, worst bone-frame
  // Frame-to-frame jumps: the angle between consecutive frames' rotations of each body relative to
  // its parent (the Pelvis's in the world), worst over the clip; and how many body-frames exceed
  // kRotationJumpThreshold (capture glitches such as a foot flipping for one frame).
  double rotation_jump_max = 0.0;  // rad
  int rotation_jump_frame = 0;     // the jump from this frame to the next
  std::string rotation_jump_body;  // SMPL body
  int rotation_jumps = 0;
};

// 30 degrees between frames: the threshold of the bundled clips' glitch scan (data/motions/cmu/README-extra.md).
inline constexpr double kRotationJumpThreshold = 0.5235987755982988;

ClipQuality clip_quality(const MotionLibrary& library, int clip, const engine::Model& model,
                         const FootContactOptions& contacts = {});

// Lowest world height of any geom (sphere, capsule, box) of the model's SMPL bodies for body
// frames in the library layout (24 x 3 positions, 24 x 4 quaternions, SMPL order).
// `lowest_body` (optional) receives the SMPL index of the body holding the lowest point.
double lowest_geom_height(const engine::Model& model, const HingeLayout& layout, const double* body_position,
                          const double* body_rotation, int* lowest_body = nullptr);

}  // namespace mpyr::humanoid
