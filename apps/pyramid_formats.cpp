// The format export: per network its state dict and ONNX model, then the reference batch, the
// PyTorch module and the manifest.
#include "apps/pyramid_formats.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "nn/activation.hpp"
#include "nn/binary_file.hpp"
#include "nn/npz_writer.hpp"
#include "nn/onnx_model.hpp"
#include "nn/torch_state_dict.hpp"
#include "pyramid/level_export.hpp"
#include "pyramid/level_reference.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

std::string number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string ports_json(const std::vector<pyramid::NetworkPort>& ports) {
  std::string out = "[";
  for (size_t i = 0; i < ports.size(); ++i) {
    const pyramid::NetworkPort& port = ports[i];
    out += std::string(i ? ", " : "") + "{\"name\": " + json_string(port.name) + ", \"dtype\": \"" +
           (port.integer ? "int64" : "float32") + "\", \"shape\": [\"batch\"" +
           (port.width > 0 ? ", " + std::to_string(port.width) : "") +
           "], \"doc\": " + json_string(port.doc) + "}";
  }
  return out + "]";
}

std::string network_json(const pyramid::LatentLevel& level, pyramid::LevelNetwork kind,
                         const PyramidFormatOptions& options) {
  const pyramid::LevelSpec& spec = level.spec();
  const pyramid::NetworkSignature signature = pyramid::network_signature(level, kind);
  const nn::MlpConfig& mlp = pyramid::network_mlp(level, kind).config();
  std::ostringstream out;
  out << "    " << json_string(signature.name) << ": {\"level\": " << spec.level << ", \"kind\": \""
      << pyramid::network_kind_name(kind) << "\", \"layers\": [";
  for (size_t i = 0; i < mlp.sizes.size(); ++i) out << (i ? ", " : "") << mlp.sizes[i];
  out << "], \"hidden_activation\": \"" << nn::activation_name(mlp.hidden)
      << "\", \"output_activation\": \"" << nn::activation_name(mlp.output)
      << "\",\n      \"latent_dim\": " << spec.latent_dim
      << ", \"proprio_dim\": " << spec.proprio_dim << ", \"goal_dim\": " << spec.goal_dim
      << ", \"output_dim\": " << spec.output_dim << ", \"phases\": " << spec.phases
      << ", \"horizon\": " << spec.horizon << ", \"goal_offsets\": [";
  for (size_t i = 0; i < spec.goal_offsets.size(); ++i)
    out << (i ? ", " : "") << spec.goal_offsets[i];
  out << "], \"obs_clip\": " << number(pyramid::network_normalizer(level, kind).clip())
      << ", \"logvar_min\": " << number(spec.logvar_min)
      << ", \"logvar_max\": " << number(spec.logvar_max)
      << ",\n      \"inputs\": " << ports_json(signature.inputs)
      << ",\n      \"outputs\": " << ports_json(signature.outputs) << ",\n      \"files\": {";
  std::string files;
  if (options.torch) files += "\"torch\": " + json_string(signature.name + ".pt");
  if (options.onnx)
    files += (files.empty() ? "" : ", ") + std::string("\"onnx\": ") +
             json_string(signature.name + ".onnx");
  out << files << "}}";
  return out.str();
}

nn::OnnxModelInfo onnx_info(const pyramid::NetworkSignature& signature,
                            const PyramidFormatOptions& options, const std::string& commit) {
  nn::OnnxModelInfo info;
  info.producer_version = commit;
  info.doc = "MotionPyramid " + signature.name + " from " + options.source +
             " (mpyr export pyramid, docs/export.md)";
  info.metadata = {{"level", std::to_string(signature.level)},
                   {"network", std::string(pyramid::network_kind_name(signature.kind))},
                   {"source", options.source},
                   {"command", options.command_line}};
  return info;
}

void add_reference(nn::NpzWriter& npz, pyramid::LatentLevel& level, pyramid::LevelNetwork kind,
                   const PyramidFormatOptions& options) {
  const std::string name = pyramid::network_name(level.spec().level, kind);
  for (const pyramid::ReferenceArray& array :
       pyramid::reference_batch(level, kind, options.reference_rows, options.seed)) {
    if (array.integers.empty())
      npz.add(name + "." + array.port, array.shape, std::span<const float>(array.floats));
    else
      npz.add(name + "." + array.port, array.shape, std::span<const int64_t>(array.integers));
  }
}

}  // namespace

int export_pyramid_formats(pyramid::PyramidModel& model, const fs::path& out_dir,
                           const PyramidFormatOptions& options) {
  std::vector<int> levels = options.levels;
  if (levels.empty())
    for (int l = 1; l <= model.num_levels(); ++l) levels.push_back(l);
  for (int l : levels)
    if (l < 1 || l > model.num_levels())
      throw std::invalid_argument("level " + std::to_string(l) + " of a pyramid with " +
                                  std::to_string(model.num_levels()) + " level(s)");
  const std::string commit = source_commit();
  fs::create_directories(out_dir);
  nn::NpzWriter reference;
  std::string networks;
  int written = 0;
  for (int l : levels) {
    pyramid::LatentLevel& level = model.level(l);
    for (pyramid::LevelNetwork kind : pyramid::kLevelNetworks) {
      const pyramid::NetworkSignature signature = pyramid::network_signature(level, kind);
      if (options.torch)
        nn::save_torch_state_dict(out_dir / (signature.name + ".pt"),
                                  pyramid::network_state_dict(level, kind));
      if (options.onnx)
        nn::save_onnx_model(out_dir / (signature.name + ".onnx"),
                            pyramid::network_onnx_graph(level, kind),
                            onnx_info(signature, options, commit));
      if (options.reference_rows > 0) add_reference(reference, level, kind, options);
      networks += (written ? ",\n" : "") + network_json(level, kind, options);
      std::string files = options.torch ? signature.name + ".pt " : "";
      if (options.onnx) files += signature.name + ".onnx";
      std::printf("%-16s %9zu parameters  %s\n", signature.name.c_str(),
                  pyramid::network_mlp(level, kind).parameters().size(), files.c_str());
      ++written;
    }
  }
  if (options.reference_rows > 0) reference.save(out_dir / "reference.npz");
  if (options.torch) nn::write_binary_file(out_dir / "pyramid_torch.py", pyramid_torch_module());

  std::ostringstream manifest;
  manifest << "{\n  \"format\": \"mpyr pyramid export\",\n  \"version\": 1,\n"
           << "  \"source\": " << json_string(options.source) << ",\n"
           << "  \"exported_by\": {\"commit\": " << json_string(commit)
           << ", \"command\": " << json_string(options.command_line) << "},\n"
           << "  \"formats\": [" << (options.torch ? "\"torch\"" : "")
           << (options.torch && options.onnx ? ", " : "") << (options.onnx ? "\"onnx\"" : "")
           << "],\n  \"onnx_opset\": 13,\n  \"torch_module\": "
           << (options.torch ? "\"pyramid_torch.py\"" : "null") << ",\n  \"reference\": ";
  if (options.reference_rows > 0)
    manifest << "{\"file\": \"reference.npz\", \"rows\": " << options.reference_rows
             << ", \"seed\": " << options.seed << "}";
  else
    manifest << "null";
  manifest << ",\n  \"networks\": {\n" << networks << "\n  }\n}\n";
  nn::write_binary_file(out_dir / "manifest.json", manifest.str());
  return written;
}

}  // namespace mpyr::apps
