// `mpyr export pyramid --format torch|onnx`: a pyramid's networks as files other tools load
// (docs/export.md). For each chosen level l and network n in (encoder, prior, decoder) it writes
// into the output directory
//   level<l>_<n>.pt      (torch) a PyTorch state dict (nn/torch_state_dict.hpp)
//   level<l>_<n>.onnx    (onnx)  an ONNX model, opset 13, dynamic batch (nn/onnx_model.hpp)
// and once
//   pyramid_torch.py     (torch) the nn.Module classes that load the state dicts
//   reference.npz        random raw inputs and the C++ outputs, "<network>.<port>" per array
//                        (pyramid/level_reference.hpp)
//   manifest.json        per network: level, kind, layer sizes, activations, normaliser clip,
//                        log-variance clamp, phases, inputs and outputs with dtypes and shapes,
//                        and its files; the source checkpoint, commit and command line
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pyramid/pyramid_model.hpp"

namespace mpyr::apps {

struct PyramidFormatOptions {
  bool torch = false;
  bool onnx = false;
  std::vector<int> levels;  // 1-based; empty: every level of the pyramid
  int reference_rows = 64;  // 0: no reference.npz
  uint64_t seed = 1;        // of the reference inputs
  std::string source;       // the checkpoint read, for the manifest
  std::string command_line;
};

// Returns the number of networks written. Throws std::invalid_argument for a level the pyramid
// lacks.
int export_pyramid_formats(pyramid::PyramidModel& model, const std::filesystem::path& out_dir,
                           const PyramidFormatOptions& options);

// The Python module written as pyramid_torch.py (apps/export/pyramid_torch.py, compiled in).
std::string_view pyramid_torch_module();

}  // namespace mpyr::apps
