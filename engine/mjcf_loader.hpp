// MJCF loader: reads the subset of MuJoCo 2.2.2's XML format described in docs/mjcf.md into a
// finalized Model, with MuJoCo's defaults, class inheritance, and mass/inertia rules. Anything
// outside the subset is an MjcfError naming the file, line and element — never silently dropped.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/model.hpp"

namespace mpyr::engine {

// A file that cannot be read, is not well-formed XML, or uses something outside the supported
// subset. what() reads "<file>:<line>: <element>: <problem>".
struct MjcfError : std::runtime_error {
  MjcfError(const std::string& file_name, int line_number, const std::string& problem);
  std::string file;  // as given to the loader
  int line = 0;      // 1-based; 0 when no line applies (e.g. the file cannot be opened)
};

// Loads an MJCF file. The returned Model has had finalize() called.
Model load_mjcf(const std::string& path);

// Loads MJCF text; `name_for_messages` stands in for the file name in errors and source_path.
Model load_mjcf_string(const std::string& xml, const std::string& name_for_messages);

}  // namespace mpyr::engine
