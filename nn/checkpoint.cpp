// Checkpoint file reading and writing. File layout (little-endian):
//   "MPYRCKPT" u32 version u32 tensor_count
//   per tensor: u32 name_length, name, u32 dtype, u32 rank, i64 dims[rank], u64 data_bytes,
//               u64 fnv1a64(data), data
//   u64 fnv1a64 of every byte before it
#include "nn/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace mpyr::nn {
namespace {

constexpr char kMagic[8] = {'M', 'P', 'Y', 'R', 'C', 'K', 'P', 'T'};
constexpr uint32_t kMaxNameLength = 4096;
constexpr uint32_t kMaxRank = 8;

uint64_t fnv1a64(const std::byte* data, size_t size) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < size; ++i) {
    hash ^= static_cast<uint64_t>(data[i]);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

size_t dtype_size(DType dtype) { return dtype == DType::Float64 ? 8 : 4; }

const char* dtype_name(DType dtype) { return dtype == DType::Float64 ? "float64" : "float32"; }

int64_t element_count(const std::vector<int64_t>& shape) {
  int64_t count = 1;
  for (int64_t dim : shape) count *= dim;
  return count;
}

class Writer {
 public:
  template <class T>
  void value(T v) {
    raw(&v, sizeof(v));
  }
  void raw(const void* data, size_t size) {
    const auto* bytes = static_cast<const std::byte*>(data);
    buffer_.insert(buffer_.end(), bytes, bytes + size);
  }
  std::vector<std::byte>& buffer() { return buffer_; }

 private:
  std::vector<std::byte> buffer_;
};

// Reads with bounds checks; `context` says which tensor a failure belongs to.
class Reader {
 public:
  Reader(const std::vector<std::byte>& data, size_t end, std::string file)
      : data_(data), end_(end), file_(std::move(file)) {}
  template <class T>
  T value(const std::string& context) {
    T v;
    raw(&v, sizeof(v), context);
    return v;
  }
  void raw(void* out, size_t size, const std::string& context) {
    if (size > end_ - position_) {
      std::ostringstream message;
      message << "checkpoint " << file_ << ": truncated in " << context << " (needs " << size
              << " bytes at offset " << position_ << ", file has " << end_ - position_ << " left)";
      throw CheckpointError(message.str());
    }
    if (size == 0) return;  // an empty tensor's out is null, which memcpy may not be given
    std::memcpy(out, data_.data() + position_, size);
    position_ += size;
  }
  size_t position() const { return position_; }
  size_t remaining() const { return end_ - position_; }
  const std::byte* at(size_t offset) const { return data_.data() + offset; }

 private:
  const std::vector<std::byte>& data_;
  size_t end_;
  std::string file_;
  size_t position_ = 0;
};

}  // namespace

std::string shape_string(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

void Checkpoint::put_bytes(const std::string& name, DType dtype, const std::vector<int64_t>& shape,
                           const void* data, size_t bytes) {
  if (name.empty() || name.size() > kMaxNameLength)
    throw std::invalid_argument("Checkpoint::put: tensor name must have 1 to 4096 characters");
  if (shape.size() > kMaxRank)
    throw std::invalid_argument("Checkpoint::put: tensor '" + name + "' has rank " +
                                std::to_string(shape.size()) + ", at most 8 is supported");
  for (int64_t dim : shape)
    if (dim < 0)
      throw std::invalid_argument("Checkpoint::put: tensor '" + name + "' has a negative dim");
  if (static_cast<size_t>(element_count(shape)) * dtype_size(dtype) != bytes)
    throw std::invalid_argument("Checkpoint::put: tensor '" + name + "' has shape " +
                                shape_string(shape) + " but " +
                                std::to_string(bytes / dtype_size(dtype)) + " values");
  CheckpointTensor tensor{name, dtype, shape, {}};
  const auto* begin = static_cast<const std::byte*>(data);
  tensor.bytes.assign(begin, begin + bytes);
  for (CheckpointTensor& existing : tensors_) {
    if (existing.name == name) {
      existing = std::move(tensor);
      return;
    }
  }
  tensors_.push_back(std::move(tensor));
}

void Checkpoint::put(const std::string& name, const std::vector<int64_t>& shape,
                     std::span<const float> data) {
  put_bytes(name, DType::Float32, shape, data.data(), data.size_bytes());
}

void Checkpoint::put(const std::string& name, const std::vector<int64_t>& shape,
                     std::span<const double> data) {
  put_bytes(name, DType::Float64, shape, data.data(), data.size_bytes());
}

void Checkpoint::put_tensor(const CheckpointTensor& tensor) {
  put_bytes(tensor.name, tensor.dtype, tensor.shape, tensor.bytes.data(), tensor.bytes.size());
}

bool Checkpoint::contains(const std::string& name) const {
  for (const CheckpointTensor& tensor : tensors_)
    if (tensor.name == name) return true;
  return false;
}

const CheckpointTensor& Checkpoint::at(const std::string& name) const {
  for (const CheckpointTensor& tensor : tensors_)
    if (tensor.name == name) return tensor;
  std::string names;
  for (const CheckpointTensor& tensor : tensors_)
    names += (names.empty() ? "" : ", ") + tensor.name;
  throw CheckpointError("checkpoint " + source_ + ": no tensor '" + name +
                        "' (it has: " + (names.empty() ? "none" : names) + ")");
}

template <class T>
void Checkpoint::get_typed(const std::string& name, const std::vector<int64_t>& expected_shape,
                           DType dtype, std::span<T> out) const {
  const CheckpointTensor& tensor = at(name);
  if (tensor.dtype != dtype)
    throw CheckpointError("checkpoint " + source_ + ": tensor '" + name + "' is " +
                          dtype_name(tensor.dtype) + ", expected " + dtype_name(dtype));
  if (tensor.shape != expected_shape)
    throw CheckpointError("checkpoint " + source_ + ": tensor '" + name + "' has shape " +
                          shape_string(tensor.shape) + ", expected " +
                          shape_string(expected_shape));
  if (out.size_bytes() != tensor.bytes.size())
    throw CheckpointError("checkpoint " + source_ + ": tensor '" + name + "' holds " +
                          std::to_string(tensor.bytes.size() / sizeof(T)) +
                          " values but the destination has room for " + std::to_string(out.size()));
  if (!tensor.bytes.empty()) std::memcpy(out.data(), tensor.bytes.data(), tensor.bytes.size());
}

void Checkpoint::get(const std::string& name, const std::vector<int64_t>& expected_shape,
                     std::span<float> out) const {
  get_typed(name, expected_shape, DType::Float32, out);
}

void Checkpoint::get(const std::string& name, const std::vector<int64_t>& expected_shape,
                     std::span<double> out) const {
  get_typed(name, expected_shape, DType::Float64, out);
}

std::vector<std::byte> Checkpoint::to_bytes() const {
  Writer writer;
  writer.raw(kMagic, sizeof(kMagic));
  writer.value<uint32_t>(kVersion);
  writer.value<uint32_t>(static_cast<uint32_t>(tensors_.size()));
  for (const CheckpointTensor& tensor : tensors_) {
    writer.value<uint32_t>(static_cast<uint32_t>(tensor.name.size()));
    writer.raw(tensor.name.data(), tensor.name.size());
    writer.value<uint32_t>(static_cast<uint32_t>(tensor.dtype));
    writer.value<uint32_t>(static_cast<uint32_t>(tensor.shape.size()));
    for (int64_t dim : tensor.shape) writer.value<int64_t>(dim);
    writer.value<uint64_t>(tensor.bytes.size());
    writer.value<uint64_t>(fnv1a64(tensor.bytes.data(), tensor.bytes.size()));
    writer.raw(tensor.bytes.data(), tensor.bytes.size());
  }
  writer.value<uint64_t>(fnv1a64(writer.buffer().data(), writer.buffer().size()));
  return std::move(writer.buffer());
}

void Checkpoint::save(const std::filesystem::path& path) const {
  const std::vector<std::byte> bytes = to_bytes();
  // A crash mid-write must never leave a half file under the real name: write a sibling temp
  // file, fsync it, then rename over the target (atomic on POSIX file systems).
  const std::filesystem::path temp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw CheckpointError("checkpoint " + path.string() + ": cannot create " + temp.string() +
                          ": " + std::strerror(errno));
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t result = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (result < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      std::filesystem::remove(temp);
      throw CheckpointError("checkpoint " + path.string() + ": write failed: " + reason);
    }
    written += static_cast<size_t>(result);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    std::filesystem::remove(temp);
    throw CheckpointError("checkpoint " + path.string() + ": flush failed: " + reason);
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::filesystem::remove(temp);
    throw CheckpointError("checkpoint " + path.string() + ": rename failed: " + error.message());
  }
}

Checkpoint Checkpoint::load(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint " + file + ": cannot open for reading");
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> data(chars.size());
  if (!chars.empty()) std::memcpy(data.data(), chars.data(), chars.size());
  return from_bytes(data, file);
}

Checkpoint Checkpoint::from_bytes(const std::vector<std::byte>& data, const std::string& file) {
  if (data.size() < sizeof(kMagic) + 8 + 8)
    throw CheckpointError("checkpoint " + file + ": truncated (" + std::to_string(data.size()) +
                          " bytes is shorter than the header)");
  // The trailing file checksum is checked last, so an error inside a tensor names that tensor.
  Reader reader(data, data.size() - 8, file);
  char magic[8];
  reader.raw(magic, sizeof(magic), "the header");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
    throw CheckpointError("checkpoint " + file + ": not a MotionPyramid checkpoint (bad magic)");
  const uint32_t version = reader.value<uint32_t>("the header");
  if (version != kVersion)
    throw CheckpointError("checkpoint " + file + ": version " + std::to_string(version) +
                          ", this build reads version " + std::to_string(kVersion));
  const uint32_t count = reader.value<uint32_t>("the header");
  Checkpoint checkpoint;
  checkpoint.source_ = file;
  std::string previous = "the header";
  for (uint32_t index = 0; index < count; ++index) {
    const std::string entry =
        "the entry of tensor #" + std::to_string(index) + " (after " + previous + ")";
    const uint32_t name_length = reader.value<uint32_t>(entry);
    if (name_length == 0 || name_length > kMaxNameLength)
      throw CheckpointError("checkpoint " + file + ": corrupt " + entry + ": name length " +
                            std::to_string(name_length));
    std::string name(name_length, '\0');
    reader.raw(name.data(), name_length, entry);
    const std::string context = "tensor '" + name + "'";
    CheckpointTensor tensor{name, static_cast<DType>(reader.value<uint32_t>(context)), {}, {}};
    if (tensor.dtype != DType::Float32 && tensor.dtype != DType::Float64)
      throw CheckpointError("checkpoint " + file + ": corrupt " + context + ": unknown dtype " +
                            std::to_string(static_cast<uint32_t>(tensor.dtype)));
    const uint32_t rank = reader.value<uint32_t>(context);
    if (rank > kMaxRank)
      throw CheckpointError("checkpoint " + file + ": corrupt " + context + ": rank " +
                            std::to_string(rank));
    for (uint32_t d = 0; d < rank; ++d) {
      const int64_t dim = reader.value<int64_t>(context);
      if (dim < 0 || dim > (int64_t{1} << 40))
        throw CheckpointError("checkpoint " + file + ": corrupt " + context + ": dimension " +
                              std::to_string(dim));
      tensor.shape.push_back(dim);
    }
    const uint64_t byte_count = reader.value<uint64_t>(context);
    // The shape's byte size without overflow: a corrupt shape may multiply past 2^64.
    uint64_t shape_bytes = dtype_size(tensor.dtype);
    bool overflow = false;
    for (const int64_t dim : tensor.shape)
      overflow = overflow || __builtin_mul_overflow(shape_bytes, static_cast<uint64_t>(dim), &shape_bytes);
    if (overflow || byte_count != shape_bytes)
      throw CheckpointError("checkpoint " + file + ": corrupt " + context + ": " +
                            std::to_string(byte_count) + " data bytes do not match shape " +
                            shape_string(tensor.shape));
    const uint64_t checksum = reader.value<uint64_t>(context);
    // Checked before allocating, so a corrupt size cannot ask for more memory than the file has.
    if (byte_count > reader.remaining())
      throw CheckpointError("checkpoint " + file + ": truncated in the data of " + context + " (needs " +
                            std::to_string(byte_count) + " bytes at offset " +
                            std::to_string(reader.position()) + ", file has " +
                            std::to_string(reader.remaining()) + " left)");
    tensor.bytes.resize(byte_count);
    reader.raw(tensor.bytes.data(), byte_count, "the data of " + context);
    if (fnv1a64(tensor.bytes.data(), tensor.bytes.size()) != checksum)
      throw CheckpointError("checkpoint " + file + ": corrupt data in " + context +
                            " (checksum mismatch)");
    checkpoint.tensors_.push_back(std::move(tensor));
    previous = context;
  }
  if (reader.position() != data.size() - 8)
    throw CheckpointError("checkpoint " + file + ": " +
                          std::to_string(data.size() - 8 - reader.position()) +
                          " unexpected bytes after " + previous);
  uint64_t file_checksum;
  std::memcpy(&file_checksum, data.data() + data.size() - 8, 8);
  if (fnv1a64(data.data(), data.size() - 8) != file_checksum)
    throw CheckpointError("checkpoint " + file +
                          ": file checksum mismatch (corrupt header or tensor names)");
  return checkpoint;
}

}  // namespace mpyr::nn
