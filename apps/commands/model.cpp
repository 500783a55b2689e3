// `mpyr model <file.xml> [--json]`: shows what the MJCF loader built from a file — bodies with
// mass, centre of mass and principal inertia, joints with type, axis and range, and the totals —
// as a table for people or as one JSON object for scripts.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/json_text.hpp"
#include "engine/mjcf_loader.hpp"

namespace mpyr::apps {
namespace {

using engine::JointType;
using engine::Model;

constexpr double kRadiansToDegrees = 180.0 / std::numbers::pi;

// Shortest text that reads back as the same double.
std::string json_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string json_array(const double* values, int n) {
  std::string out = "[";
  for (int k = 0; k < n; ++k) out += (k ? ", " : "") + json_number(values[k]);
  return out + "]";
}

bool has_range(const Model& m, int j) {
  return m.joint_type[j] != JointType::Free && m.joint_limited[j];
}

void print_json(const Model& m) {
  std::string out = "{\n";
  out += "  \"model\": " + json_string(m.name) + ",\n";
  out += "  \"file\": " + json_string(m.source_path) + ",\n";
  out += "  \"totals\": {\"nbody\": " + std::to_string(m.nbody()) +
         ", \"njoint\": " + std::to_string(m.njoint()) + ", \"nq\": " + std::to_string(m.nq) +
         ", \"nv\": " + std::to_string(m.nv) + ", \"ngeom\": " + std::to_string(m.ngeom()) +
         ", \"nu\": " + std::to_string(m.nu()) +
         ", \"total_mass_kg\": " + json_number(m.total_mass()) + "},\n";
  out += "  \"bodies\": [\n";
  for (int b = 0; b < m.nbody(); ++b) {
    const int parent = m.body_parent[b];
    out +=
        "    {\"id\": " + std::to_string(b) + ", \"name\": " + json_string(m.body_name[b]) +
        ", \"parent\": " + (parent < 0 ? std::string("null") : json_string(m.body_name[parent])) +
        ", \"parent_id\": " + std::to_string(parent) +
        ", \"mass_kg\": " + json_number(m.body_mass[b]) +
        ", \"com_body_frame_m\": " + json_array(m.body_com[b].data(), 3) +
        ", \"principal_inertia_kg_m2\": " + json_array(m.body_principal_inertia[b].data(), 3) +
        "}" + (b + 1 < m.nbody() ? "," : "") + "\n";
  }
  out += "  ],\n  \"joints\": [\n";
  for (int j = 0; j < m.njoint(); ++j) {
    const bool free = m.joint_type[j] == JointType::Free;
    out += "    {\"id\": " + std::to_string(j) + ", \"name\": " + json_string(m.joint_name[j]) +
           ", \"type\": " + json_string(engine::to_string(m.joint_type[j])) +
           ", \"body\": " + json_string(m.body_name[m.joint_body[j]]) + ", \"axis_body_frame\": " +
           (free ? std::string("null") : json_array(m.joint_axis[j].data(), 3)) +
           ", \"limited\": " + (has_range(m, j) ? "true" : "false") + ", \"range_rad\": " +
           (has_range(m, j) ? json_array(m.joint_range[j].data(), 2) : std::string("null")) + "}" +
           (j + 1 < m.njoint() ? "," : "") + "\n";
  }
  out += "  ]\n}\n";
  std::cout << out;
}

std::string display_name(const std::string& name) { return name.empty() ? "(unnamed)" : name; }

void print_table(const Model& m) {
  size_t name_width = 9;
  for (const auto& n : m.body_name) name_width = std::max(name_width, display_name(n).size());
  for (const auto& n : m.joint_name) name_width = std::max(name_width, display_name(n).size());
  const int w = static_cast<int>(name_width);

  std::printf("model \"%s\" from %s\n\n", m.name.c_str(), m.source_path.c_str());
  std::printf("bodies (%d); centre of mass and principal inertia in the body frame\n", m.nbody());
  std::printf("  %3s  %-*s  %-*s  %10s  %-31s  %s\n", "id", w, "name", w, "parent", "mass [kg]",
              "com x y z [m]", "principal inertia [kg m^2]");
  for (int b = 0; b < m.nbody(); ++b) {
    const int parent = m.body_parent[b];
    const auto& c = m.body_com[b];
    const auto& i = m.body_principal_inertia[b];
    std::printf("  %3d  %-*s  %-*s  %10.5f  %9.5f %9.5f %9.5f    %.4e %.4e %.4e\n", b, w,
                display_name(m.body_name[b]).c_str(), w,
                parent < 0 ? "-" : display_name(m.body_name[parent]).c_str(), m.body_mass[b], c[0],
                c[1], c[2], i[0], i[1], i[2]);
  }
  std::printf("\njoints (%d); axis in the body frame, range in degrees\n", m.njoint());
  std::printf("  %3s  %-*s  %-5s  %-*s  %-24s  %s\n", "id", w, "name", "type", w, "body", "axis",
              "range [deg]");
  for (int j = 0; j < m.njoint(); ++j) {
    const bool free = m.joint_type[j] == JointType::Free;
    char axis[64] = "-";
    if (!free) {
      const auto& a = m.joint_axis[j];
      std::snprintf(axis, sizeof axis, "%7.4f %7.4f %7.4f", a[0], a[1], a[2]);
    }
    char range[64] = "-";
    if (!free) {
      if (has_range(m, j)) {
        std::snprintf(range, sizeof range, "%.4g .. %.4g", m.joint_range[j][0] * kRadiansToDegrees,
                      m.joint_range[j][1] * kRadiansToDegrees);
      } else {
        std::snprintf(range, sizeof range, "unlimited");
      }
    }
    std::printf("  %3d  %-*s  %-5s  %-*s  %-24s  %s\n", j, w, display_name(m.joint_name[j]).c_str(),
                engine::to_string(m.joint_type[j]), w,
                display_name(m.body_name[m.joint_body[j]]).c_str(), axis, range);
  }
  std::printf("\ntotals: nbody %d, njoint %d, nq %d, nv %d, ngeom %d, nu %d, total mass %.6g kg\n",
              m.nbody(), m.njoint(), m.nq, m.nv, m.ngeom(), m.nu(), m.total_mass());
}

cli::Run setup(CLI::App& app) {
  struct Options {
    bool json = false;
    std::vector<std::string> files;
  };
  auto o = std::make_shared<Options>();
  cli::add_positionals(app, "FILE", o->files, 1, 1, "the MJCF file");
  cli::add_flag(app, "json", o->json, "print the model as one JSON object");
  return [o](const cli::Invocation&) {
    const Model model = engine::load_mjcf(o->files[0]);
    if (o->json) {
      print_json(model);
    } else {
      print_table(model);
    }
    return 0;
  };
}

const cli::Registrar registrar(
    {"model", "print the bodies, joints and totals the MJCF loader builds from a file", setup});

}  // namespace
}  // namespace mpyr::apps
