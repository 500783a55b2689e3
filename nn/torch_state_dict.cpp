// The state dict's pickle (the few protocol-2 opcodes it needs) and its zip records.
#include "nn/torch_state_dict.hpp"

#include <bit>
#include <limits>
#include <stdexcept>

#include "nn/binary_file.hpp"
#include "nn/zip_writer.hpp"

namespace mpyr::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "storages are written as in memory");

// Pickle opcodes (Python's Lib/pickle.py names).
constexpr char kProto = '\x80', kGlobal = 'c', kEmptyTuple = ')', kReduce = 'R', kMark = '(',
               kTuple = 't', kBinUnicode = 'X', kBinInt1 = 'K', kBinInt2 = 'M', kBinInt = 'J',
               kLong1 = '\x8a', kNewFalse = '\x89', kBinPersId = 'Q', kSetItems = 'u', kStop = '.';

class Pickle {
 public:
  Pickle() {
    out_.push_back(kProto);
    out_.push_back('\x02');
  }
  void op(char code) { out_.push_back(code); }
  void global(const std::string& module, const std::string& name) {
    out_.push_back(kGlobal);
    out_ += module + "\n" + name + "\n";
  }
  void text(const std::string& value) {
    out_.push_back(kBinUnicode);
    le(static_cast<uint64_t>(value.size()), 4);
    out_ += value;
  }
  void integer(int64_t value) {
    if (value >= 0 && value < 256) {
      out_.push_back(kBinInt1);
      le(static_cast<uint64_t>(value), 1);
    } else if (value >= 0 && value < 65536) {
      out_.push_back(kBinInt2);
      le(static_cast<uint64_t>(value), 2);
    } else if (value >= std::numeric_limits<int32_t>::min() &&
               value <= std::numeric_limits<int32_t>::max()) {
      out_.push_back(kBinInt);
      le(static_cast<uint64_t>(value), 4);
    } else {  // two's complement in 8 bytes
      out_.push_back(kLong1);
      out_.push_back('\x08');
      le(static_cast<uint64_t>(value), 8);
    }
  }
  void tuple(const std::vector<int64_t>& values) {
    op(kMark);
    for (int64_t v : values) integer(v);
    op(kTuple);
  }
  // collections.OrderedDict(): the container and every tensor's (empty) backward hooks.
  void ordered_dict() {
    global("collections", "OrderedDict");
    op(kEmptyTuple);
    op(kReduce);
  }
  std::string finish() {
    out_.push_back(kStop);
    return std::move(out_);
  }

 private:
  void le(uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
  }
  std::string out_;
};

int64_t checked_count(const StateDictTensor& tensor) {
  int64_t count = 1;
  for (int64_t dim : tensor.shape) {
    if (dim < 0) throw std::invalid_argument("state dict: " + tensor.name + ": negative dimension");
    count *= dim;
  }
  if (count != static_cast<int64_t>(tensor.values.size()))
    throw std::invalid_argument("state dict: " + tensor.name + " has " +
                                std::to_string(tensor.values.size()) + " values for a shape of " +
                                std::to_string(count));
  return count;
}

std::vector<int64_t> c_order_strides(const std::vector<int64_t>& shape) {
  std::vector<int64_t> strides(shape.size(), 1);
  for (size_t i = shape.size(); i-- > 1;) strides[i - 1] = strides[i] * shape[i];
  return strides;
}

}  // namespace

std::string torch_state_dict_bytes(std::span<const StateDictTensor> tensors) {
  Pickle pickle;
  pickle.ordered_dict();
  pickle.op(kMark);
  for (size_t k = 0; k < tensors.size(); ++k) {
    const StateDictTensor& tensor = tensors[k];
    for (size_t j = 0; j < k; ++j)
      if (tensors[j].name == tensor.name)
        throw std::invalid_argument("state dict: " + tensor.name + " twice");
    const int64_t count = checked_count(tensor);
    pickle.text(tensor.name);
    pickle.global("torch._utils", "_rebuild_tensor_v2");
    pickle.op(kMark);
    pickle.op(kMark);  // the persistent id of the storage
    pickle.text("storage");
    pickle.global("torch", "FloatStorage");
    pickle.text(std::to_string(k));
    pickle.text("cpu");
    pickle.integer(count);
    pickle.op(kTuple);
    pickle.op(kBinPersId);
    pickle.integer(0);  // storage offset
    pickle.tuple(tensor.shape);
    pickle.tuple(c_order_strides(tensor.shape));
    pickle.op(kNewFalse);  // requires_grad
    pickle.ordered_dict();
    pickle.op(kTuple);
    pickle.op(kReduce);
  }
  pickle.op(kSetItems);

  ZipWriter zip(64);
  zip.add("archive/data.pkl", pickle.finish());
  for (size_t k = 0; k < tensors.size(); ++k) {
    const std::vector<float>& values = tensors[k].values;
    zip.add("archive/data/" + std::to_string(k),
            {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float)});
  }
  zip.add("archive/version", "3\n");
  return zip.finish();
}

void save_torch_state_dict(const std::filesystem::path& path,
                           std::span<const StateDictTensor> tensors) {
  write_binary_file(path, torch_state_dict_bytes(tensors));
}

}  // namespace mpyr::nn
