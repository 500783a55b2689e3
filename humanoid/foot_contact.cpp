// Contact detection and root-height pinning. Only the root height changes, never a joint angle,
// so bone directions stay what retargeting made them.
#include "humanoid/foot_contact.hpp"

#include <algorithm>
#include <cmath>

namespace mpyr::humanoid {

namespace {

std::vector<SmplPose> poses_of(const RetargetedMotion& motion, const SmplSkeleton& smpl) {
  std::vector<SmplPose> poses;
  poses.reserve(static_cast<std::size_t>(motion.frame_count));
  for (int f = 0; f < motion.frame_count; ++f) poses.push_back(motion.pose(smpl, f));
  return poses;
}

double horizontal_speed(const std::vector<SmplPose>& poses, int frame, int joint, double frame_time) {
  const int n = static_cast<int>(poses.size());
  const int f0 = std::max(frame - 1, 0), f1 = std::min(frame + 1, n - 1);
  if (f1 == f0) return 0.0;
  const auto& a = poses[static_cast<std::size_t>(f0)].position[static_cast<std::size_t>(joint)];
  const auto& b = poses[static_cast<std::size_t>(f1)].position[static_cast<std::size_t>(joint)];
  return std::hypot(b[0] - a[0], b[1] - a[1]) / ((f1 - f0) * frame_time);
}

std::vector<std::array<bool, 2>> contacts_of(const std::vector<SmplPose>& poses, const SmplSkeleton& smpl,
                                             double frame_time, const FootContactOptions& options) {
  std::vector<std::array<bool, 2>> contacts(poses.size());
  for (std::size_t f = 0; f < poses.size(); ++f)
    for (int side = 0; side < 2; ++side) {
      const int ankle = side == 0 ? 3 : 7;
      const double speed = std::min(horizontal_speed(poses, static_cast<int>(f), ankle, frame_time),
                                    horizontal_speed(poses, static_cast<int>(f), ankle + 1, frame_time));
      contacts[f][static_cast<std::size_t>(side)] =
          lowest_foot_height(smpl, poses[f], side) <= options.max_height && speed <= options.max_speed;
    }
  return contacts;
}

}  // namespace

std::vector<std::array<bool, 2>> detect_foot_contacts(const RetargetedMotion& motion, const SmplSkeleton& smpl,
                                                      const FootContactOptions& options) {
  return contacts_of(poses_of(motion, smpl), smpl, motion.frame_time, options);
}

std::vector<double> pin_stance_feet(RetargetedMotion& motion, const SmplSkeleton& smpl, const FootContactOptions& options) {
  const std::vector<SmplPose> poses = poses_of(motion, smpl);
  const auto contacts = contacts_of(poses, smpl, motion.frame_time, options);
  const int n = motion.frame_count;
  std::vector<double> shift(static_cast<std::size_t>(n), 0.0);
  std::vector<int> anchors;
  for (int f = 0; f < n; ++f)
    if (contacts[static_cast<std::size_t>(f)][0] || contacts[static_cast<std::size_t>(f)][1]) {
      shift[static_cast<std::size_t>(f)] = -lowest_foot_height(smpl, poses[static_cast<std::size_t>(f)]);
      anchors.push_back(f);
    }
  if (anchors.empty()) return shift;
  std::size_t next = 0;
  for (int f = 0; f < n; ++f) {
    while (next < anchors.size() && anchors[next] < f) ++next;
    if (next < anchors.size() && anchors[next] == f) continue;
    const auto at = [&](std::size_t i) { return shift[static_cast<std::size_t>(anchors[i])]; };
    if (next == 0) {
      shift[static_cast<std::size_t>(f)] = at(0);
    } else if (next == anchors.size()) {
      shift[static_cast<std::size_t>(f)] = at(anchors.size() - 1);
    } else {
      const int f0 = anchors[next - 1], f1 = anchors[next];
      const double t = static_cast<double>(f - f0) / (f1 - f0);
      shift[static_cast<std::size_t>(f)] = (1 - t) * at(next - 1) + t * at(next);
    }
  }
  // An interpolated shift must not push a fast, low foot (a kick, a shuffle) through the floor.
  for (int f = 0; f < n; ++f) {
    const auto uf = static_cast<std::size_t>(f);
    shift[uf] = std::max(shift[uf], -lowest_foot_height(smpl, poses[uf]));
    motion.root_position[uf][2] += shift[uf];
  }
  return shift;
}

}  // namespace mpyr::humanoid
