// Resampling and import. Time k / fps maps to source frame position k / fps / frame_time; the last
// output frame is the last one not past the source's end, so a clip is never extrapolated.
#include "humanoid/motion_import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "humanoid/foot_contact.hpp"
#include "humanoid/hinge_angles.hpp"
#include "humanoid/leg_ik.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

RetargetedMotion resample_motion(const RetargetedMotion& motion, double fps) {
  if (!(fps > 0) || motion.frame_count < 1 || !(motion.frame_time > 0))
    throw std::invalid_argument("resample_motion: '" + motion.source + "' needs frames, a frame time and fps > 0");
  constexpr int joints = kSmplJointCount - 1;
  const double duration = (motion.frame_count - 1) * motion.frame_time;
  // The 1e-9 keeps a frame that falls on the end exactly despite rounding.
  const int frames = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  RetargetedMotion out = motion;
  out.frame_time = 1.0 / fps;
  out.frame_count = frames;
  out.root_position.resize(static_cast<std::size_t>(frames));
  out.root_rotation.resize(static_cast<std::size_t>(frames));
  out.joint_rotation.resize(static_cast<std::size_t>(frames) * joints);
  for (int k = 0; k < frames; ++k) {
    const double at = std::min(k / fps / motion.frame_time, static_cast<double>(motion.frame_count - 1));
    const int i0 = std::min(static_cast<int>(at), motion.frame_count - 1);
    const int i1 = std::min(i0 + 1, motion.frame_count - 1);
    const double t = at - i0;
    const auto u0 = static_cast<std::size_t>(i0), u1 = static_cast<std::size_t>(i1), uk = static_cast<std::size_t>(k);
    for (std::size_t a = 0; a < 3; ++a)
      out.root_position[uk][a] = (1 - t) * motion.root_position[u0][a] + t * motion.root_position[u1][a];
    out.root_rotation[uk] = quat_slerp(motion.root_rotation[u0], motion.root_rotation[u1], t);
    for (std::size_t j = 0; j < joints; ++j)
      out.joint_rotation[uk * joints + j] = quat_slerp(motion.joint_rotation[u0 * joints + j], motion.joint_rotation[u1 * joints + j], t);
  }
  return out;
}

MotionClip clip_from_motion(const RetargetedMotion& motion, const std::string& name) {
  MotionClip clip;
  clip.name = name;
  clip.source = motion.source;
  clip.fps = 1.0 / motion.frame_time;
  clip.frame_count = motion.frame_count;
  for (int f = 0; f < motion.frame_count; ++f) {
    const auto& p = motion.root_position[static_cast<std::size_t>(f)];
    clip.root_position.insert(clip.root_position.end(), p.begin(), p.end());
    Quat q = quat_normalized(motion.root_rotation[static_cast<std::size_t>(f)]);
    // Keep the root quaternion's sign continuous, so a lerp of neighbouring frames never crosses 0.
    if (f > 0) {
      const double* prev = &clip.root_rotation[clip.root_rotation.size() - 4];
      if (prev[0] * q[0] + prev[1] * q[1] + prev[2] * q[2] + prev[3] * q[3] < 0) q = {-q[0], -q[1], -q[2], -q[3]};
    }
    clip.root_rotation.insert(clip.root_rotation.end(), q.begin(), q.end());
  }
  clip.hinge_angle = hinge_angle_track(motion.joint_rotation, motion.frame_count);
  return clip;
}

RetargetedMotion amass_to_motion(const AmassMotion& amass, const SmplSkeleton& smpl, Grounding ground) {
  if (amass.frame_count < 1 || amass.pose_width < 66 || !(amass.mocap_framerate > 0))
    throw MotionFileError(amass.source, 0, "expected at least one frame of 22 or more joints and a frame rate");
  RetargetedMotion m;
  m.source = amass.source;
  m.frame_time = 1.0 / amass.mocap_framerate;
  m.frame_count = amass.frame_count;
  const int width = amass.pose_width;
  const int body_joints = std::min(amass.joint_count(), width == 72 ? 24 : 22);
  for (int f = 0; f < amass.frame_count; ++f) {
    const double* pose = &amass.poses[static_cast<std::size_t>(f) * static_cast<std::size_t>(width)];
    const double* trans = &amass.trans[static_cast<std::size_t>(f) * 3];
    m.root_position.push_back({trans[0], trans[1], trans[2]});
    m.root_rotation.push_back(quat_from_rotation_vector({pose[0], pose[1], pose[2]}));
    for (int j = 1; j < kSmplJointCount; ++j) {
      const Quat local = j < body_joints ? quat_from_rotation_vector({pose[3 * j], pose[3 * j + 1], pose[3 * j + 2]}) : quat_identity();
      // The humanoid's joint rotation is relative to its rest frame in the parent; below the Pelvis
      // the asset's rest rotations are identity, and conjugating keeps this right if one is not.
      const Quat& rest = smpl.rest_quat[static_cast<std::size_t>(j)];
      m.joint_rotation.push_back(quat_multiply(quat_conjugate(rest), quat_multiply(local, rest)));
    }
  }
  ground_motion(m, smpl, ground);
  return m;
}

MotionClip import_motion_file(const std::string& path, const SmplSkeleton& smpl, const ImportOptions& options,
                              ImportReport* report) {
  return clip_from_motion(import_motion(path, smpl, options, report), std::filesystem::path(path).stem().string());
}

RetargetedMotion import_motion(const std::string& path, const SmplSkeleton& smpl, const ImportOptions& options,
                               ImportReport* report) {
  const std::filesystem::path p(path);
  std::string extension = p.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (report != nullptr) *report = ImportReport{};
  RetargetedMotion motion;
  if (extension == ".bvh") {
    motion = retarget_bvh(load_bvh(path), smpl, options.config);
  } else if (extension == ".npz") {
    const AmassMotion amass = load_amass_npz(path);
    if (report != nullptr) report->ignored_body_shape = !amass.betas.empty() || amass.has_gender;
    motion = amass_to_motion(amass, smpl);
  } else {
    throw MotionFileError(path, 0, "expected a .bvh or .npz file, found extension '" + extension + "'");
  }
  if (options.pin_feet) pin_stance_feet(motion, smpl);
  RetargetedMotion resampled = resample_motion(motion, options.fps);
  // At the output rate, after resampling: the contacts solved for are then exactly the ones the
  // library's quality report detects, and interpolation cannot lift a solved foot again.
  if (options.pin_feet && options.leg_ik) pin_stance_feet_ik(resampled, smpl);
  return resampled;
}

}  // namespace mpyr::humanoid
