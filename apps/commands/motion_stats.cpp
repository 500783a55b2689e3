// `mpyr motion stats SET [--json]`: the clips of a motion-set file with their quality report
// (contacts, skating, penetration, joint ranges, bone lengths) as a table or one JSON object.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "engine/mjcf_loader.hpp"
#include "humanoid/motion_quality.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::apps {
namespace {

std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", c);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

struct StatsOptions {
  std::vector<std::string> set;
  bool json = false;
  std::string model = default_model_path();
};

int motion_stats_main(const StatsOptions& o) {
  const bool json = o.json;
  const std::string& model_path = o.model;
  const std::string& path = o.set[0];
  const engine::Model model = engine::load_mjcf(model_path);
  const humanoid::MotionLibrary library(humanoid::load_motion_set(path), model);
  constexpr double deg = 180.0 / std::numbers::pi;
  int name_width = 10;  // the clip column fits the longest name (folder imports: "ACCAD/Male1/Walk")
  for (int c = 0; c < library.clip_count(); ++c) name_width = std::max(name_width, static_cast<int>(library.clip(c).name.size()));
  if (json) {
    std::printf("{\"motion_set\":%s,\"clips\":[", quoted(path).c_str());
  } else {
    std::printf("motion set %s: %d clips\n", path.c_str(), library.clip_count());
    std::printf("%-*s %6s %7s %6s | %7s %8s %8s | %8s %8s | %8s %-8s | %8s %8s %-12s | %8s | %6s %8s %-14s\n", name_width, "clip", "frames", "sec", "fps", "contact",
                "c_h_max", "c<=2cm", "skate", "skate95", "lowest", "body", "range%", "rng_max", "worst", "bone_err", "jumps", "jump_max", "at");
    std::printf("%-*s %6s %7s %6s | %7s %8s %8s | %8s %8s | %8s %-8s | %8s %8s %-12s | %8s | %6s %8s %-14s\n", name_width, "", "", "s", "Hz", "%", "cm", "%", "m/s",
                "m/s", "cm", "", "%", "deg", "hinge", "mm", ">30deg", "deg", "body@frame");
  }
  for (int c = 0; c < library.clip_count(); ++c) {
    const humanoid::ClipQuality q = humanoid::clip_quality(library, c, model);
    const humanoid::MotionClip& clip = library.clip(c);
    if (json) {
      std::printf("%s{\"name\":%s,\"source\":%s,\"frames\":%d,\"duration_s\":%s,\"fps\":%s,\"weight\":%s,"
                  "\"contact_fraction\":%s,\"contact_height_max_m\":%s,\"contact_height_p95_m\":%s,\"contact_within_2cm\":%s,"
                  "\"skate_mean_mps\":%s,\"skate_p95_mps\":%s,\"lowest_point_m\":%s,\"lowest_frame\":%d,\"lowest_body\":%s,"
                  "\"range_violation_fraction\":%s,\"range_violation_max_rad\":%s,\"range_violation_worst\":%s,"
                  "\"bone_length_error_max_m\":%s,\"rotation_jumps\":%d,\"rotation_jump_max_rad\":%s,"
                  "\"rotation_jump_frame\":%d,\"rotation_jump_body\":%s}",
                  c ? "," : "", quoted(q.name).c_str(), quoted(clip.source).c_str(), q.frames, number(q.duration).c_str(),
                  number(clip.fps).c_str(), number(clip.weight).c_str(), number(q.contact_fraction).c_str(),
                  number(q.contact_height_max).c_str(), number(q.contact_height_p95).c_str(), number(q.contact_within_2cm).c_str(),
                  number(q.skate_mean).c_str(), number(q.skate_p95).c_str(), number(q.lowest_point).c_str(), q.lowest_frame, quoted(q.lowest_body).c_str(),
                  number(q.range_violation_fraction).c_str(), number(q.range_violation_max).c_str(),
                  quoted(q.range_violation_worst).c_str(), number(q.bone_length_error_max).c_str(), q.rotation_jumps,
                  number(q.rotation_jump_max).c_str(), q.rotation_jump_frame, quoted(q.rotation_jump_body).c_str());
    } else {
      const std::string at = q.rotation_jump_body + "@" + std::to_string(q.rotation_jump_frame);
      std::printf("%-*s %6d %7.2f %6.1f | %7.1f %8.2f %8.1f | %8.3f %8.3f | %8.2f %-8s | %8.2f %8.1f %-12s | %8.4f | %6d %8.1f %-14s%s\n", name_width, q.name.c_str(),
                  q.frames, q.duration, clip.fps, 100 * q.contact_fraction, 100 * q.contact_height_max, 100 * q.contact_within_2cm,
                  q.skate_mean, q.skate_p95, 100 * q.lowest_point, q.lowest_body.c_str(), 100 * q.range_violation_fraction, deg * q.range_violation_max,
                  q.range_violation_worst.empty() ? "-" : q.range_violation_worst.c_str(), 1000 * q.bone_length_error_max,
                  q.rotation_jumps, deg * q.rotation_jump_max, at.c_str(), q.rotation_jumps > 0 ? "  <- jumps" : "");
    }
  }
  if (json) std::printf("]}\n");
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<StatsOptions>();
  cli::add_positionals(app, "SET", o->set, 1, 1, "the motion-set file");
  cli::add_flag(app, "json", o->json, "print the report as one JSON object");
  cli::add_string(app, "model", o->model, "the humanoid the clips play on (MJCF)", "FILE");
  return [o](const cli::Invocation&) { return motion_stats_main(*o); };
}

const cli::Registrar registrar({"motion stats",
                                "clips of a motion-set file with their quality report", setup});

}  // namespace
}  // namespace mpyr::apps
