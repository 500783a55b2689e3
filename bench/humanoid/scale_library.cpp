// Cache of scale libraries, one per clip count.
#include "bench/humanoid/scale_library.hpp"

#include <chrono>
#include <map>
#include <string>

#include "bench/humanoid/process_memory.hpp"
#include "bench/humanoid/synthetic_motion_set.hpp"

namespace mpyr::bench {
namespace {

std::map<int, ScaleLibrary>& cache() {
  static std::map<int, ScaleLibrary> libraries;
  return libraries;
}

template <class Vector>
std::size_t bytes(const Vector& v) {
  return v.size() * sizeof(typename Vector::value_type);
}

}  // namespace

LibraryFootprint footprint(const humanoid::MotionLibrary& library) {
  LibraryFootprint f;
  for (int c = 0; c < library.clip_count(); ++c) {
    const humanoid::MotionLibrary::Frames& fr = library.frames(c);
    f.frames += static_cast<std::size_t>(fr.clip.frame_count);
    f.hours += fr.clip.duration() / 3600.0;
    f.clip_bytes +=
        bytes(fr.clip.root_position) + bytes(fr.clip.root_rotation) + bytes(fr.clip.hinge_angle);
    f.derived_bytes += bytes(fr.body_position) + bytes(fr.body_rotation) +
                       bytes(fr.body_linear_velocity) + bytes(fr.body_angular_velocity) +
                       bytes(fr.hinge_velocity) + bytes(fr.arc_angle) + bytes(fr.arc_toward);
  }
  return f;
}

const ScaleLibrary& scale_library(int clips) {
  ScaleLibrary& entry = cache()[clips];
  if (entry.library) return entry;
  const engine::Model& model = humanoid_model();
  const std::size_t before = resident_bytes();
  humanoid::MotionSet set = synthetic_motion_set(model, clips);
  const auto start = std::chrono::steady_clock::now();
  entry.library = std::make_unique<const humanoid::MotionLibrary>(std::move(set), model);
  entry.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t after = resident_bytes();
  entry.resident_growth = after > before ? after - before : 0;
  entry.footprint = footprint(*entry.library);
  return entry;
}

void drop_scale_library(int clips) { cache().erase(clips); }

}  // namespace mpyr::bench
