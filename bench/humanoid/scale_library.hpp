// Motion libraries of synthetic sets (synthetic_motion_set.hpp) shared by the scale benchmarks:
// built at most once per clip count and process, with what building cost and what they hold.
#pragma once

#include <cstddef>
#include <memory>

#include "humanoid/motion_library.hpp"

namespace mpyr::bench {

struct LibraryFootprint {
  std::size_t frames = 0;
  double hours = 0.0;             // sum of the clips' durations
  std::size_t clip_bytes = 0;     // the clips' own arrays (root pose, hinge angles)
  std::size_t derived_bytes = 0;  // what the library derives per frame (MotionLibrary::Frames)
  double bytes_per_hour() const { return hours > 0 ? (clip_bytes + derived_bytes) / hours : 0.0; }
};
// From the sizes of the library's per-frame vectors.
LibraryFootprint footprint(const humanoid::MotionLibrary& library);

struct ScaleLibrary {
  std::unique_ptr<const humanoid::MotionLibrary> library;
  LibraryFootprint footprint;
  double build_seconds = 0.0;       // MotionLibrary constructor alone, wall clock
  std::size_t resident_growth = 0;  // VmRSS after the build minus before the set was made
};

// The library of synthetic_motion_set(humanoid_model(), clips), built on first use.
const ScaleLibrary& scale_library(int clips);
// Frees it (the 10,000-clip library holds ~14 GB), e.g. before the file benchmarks.
void drop_scale_library(int clips);

}  // namespace mpyr::bench
