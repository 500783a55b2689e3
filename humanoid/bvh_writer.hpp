// BVH writer for any skeleton + motion in the BvhMotion representation (a parsed file, a
// retargeted clip or a simulated rollout), readable by parse_bvh, Blender and other tools.
#pragma once

#include <string>

#include "humanoid/bvh.hpp"

namespace mpyr::humanoid {

struct BvhWriteOptions {
  int decimals = 6;  // digits after the point of OFFSETs and channel values (1e-6 degree)
};

// Throws std::invalid_argument naming the first inconsistency (parent order, names that would not
// read back, overlapping or out-of-range channel slots, non-finite values, value count).
void validate_bvh_motion(const BvhMotion& motion);

std::string write_bvh(const BvhMotion& motion, const BvhWriteOptions& options = {});
// Throws std::runtime_error naming the path when the file cannot be written.
void save_bvh(const std::string& path, const BvhMotion& motion, const BvhWriteOptions& options = {});

}  // namespace mpyr::humanoid
