// PyTorch state dicts written without PyTorch: the zip file torch.save makes of an
// OrderedDict[str, Tensor] of contiguous float32 CPU tensors, so that `torch.load(path)` (and
// `torch.load(path, weights_only=True)`) returns it and `module.load_state_dict` takes it.
//
// Layout (PyTorch's serialisation format, file version 3), under one top folder `archive/`:
//   archive/data.pkl   pickle protocol 2: OrderedDict of name -> torch._utils._rebuild_tensor_v2(
//                      storage, offset 0, shape, C-order strides, requires_grad False,
//                      OrderedDict()), each storage a persistent id
//                      ('storage', torch.FloatStorage, "<k>", 'cpu', numel)
//   archive/data/<k>   the k-th tensor's float32 values, little-endian, C order, 64-byte aligned
//   archive/version    "3\n"
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace mpyr::nn {

struct StateDictTensor {
  std::string name;            // the state-dict key, e.g. "mlp.layers.0.weight"
  std::vector<int64_t> shape;  // empty for a scalar
  std::vector<float> values;   // product(shape) values in C order
};

// The file's bytes; tensors keep their order. Throws std::invalid_argument when a tensor's
// values do not fill its shape or a name repeats.
std::string torch_state_dict_bytes(std::span<const StateDictTensor> tensors);
void save_torch_state_dict(const std::filesystem::path& path,
                           std::span<const StateDictTensor> tensors);

}  // namespace mpyr::nn
