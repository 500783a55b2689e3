// The export writers byte by byte where a format fixes the bytes (protobuf varints, the npy
// header), and read back by the project's zip (libzip) and npy readers (humanoid/zip_reader.hpp,
// humanoid/npz.hpp) where a reader exists: entries, CRCs, data alignment, values. PyTorch and
// ONNX themselves read the files in tests/apps/export_formats_check.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "humanoid/npz.hpp"
#include "humanoid/zip_reader.hpp"
#include "nn/export_layers.hpp"
#include "nn/npz_writer.hpp"
#include "nn/onnx_model.hpp"
#include "nn/protobuf_writer.hpp"
#include "nn/torch_state_dict.hpp"
#include "nn/zip_writer.hpp"

namespace mpyr::nn {
namespace {

std::vector<unsigned char> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

std::string entry_text(const humanoid::ZipArchive& archive, const std::string& name) {
  const humanoid::ZipEntry* entry = archive.find(name);
  if (entry == nullptr) return "<missing>";
  const std::vector<unsigned char> data = archive.extract(*entry, 1 << 20);
  return {data.begin(), data.end()};
}

// Where an entry's data starts: after its local header (30 bytes), the name and the extra field.
// The reader (libzip) does not expose offsets, so the test finds the local header itself: the
// signature PK\3\4 followed, at byte 30, by the entry's name.
uint64_t data_offset(const std::string& zip, const humanoid::ZipEntry& entry) {
  const auto u16 = [&](uint64_t at) {
    return static_cast<uint64_t>(static_cast<unsigned char>(zip[at])) |
           static_cast<uint64_t>(static_cast<unsigned char>(zip[at + 1])) << 8;
  };
  for (uint64_t at = 0; at + 30 + entry.name.size() <= zip.size(); ++at) {
    if (zip.compare(at, 4, "PK\x03\x04") != 0 || u16(at + 26) != entry.name.size() ||
        zip.compare(at + 30, entry.name.size(), entry.name) != 0)
      continue;
    return at + 30 + u16(at + 26) + u16(at + 28);
  }
  ADD_FAILURE() << "no local header for " << entry.name;
  return 1;  // not a multiple of the alignment
}

TEST(ProtoWriter, EncodesTheWireFormat) {
  ProtoWriter varint;
  varint.varint(1, 150);  // the protobuf documentation's example: 08 96 01
  EXPECT_EQ(varint.str(), std::string("\x08\x96\x01", 3));
  ProtoWriter negative;
  negative.varint(2, -1);  // two's complement: ten bytes after the key
  EXPECT_EQ(negative.str(), std::string("\x10\xff\xff\xff\xff\xff\xff\xff\xff\xff\x01", 11));
  ProtoWriter text;
  text.bytes(3, "abc");  // wire type 2: key 0x1a, length, bytes
  EXPECT_EQ(text.str(), std::string("\x1a\x03"
                                    "abc",
                                    5));
  ProtoWriter real;
  real.float32(4, 1.0f);  // wire type 5: key 0x25, 0x3f800000 little-endian
  EXPECT_EQ(real.str(), std::string("\x25\x00\x00\x80\x3f", 5));
  ProtoWriter outer;
  outer.message(20, varint);  // field 20 needs a two-byte key: (20 << 3 | 2) = 0xa2 0x01
  EXPECT_EQ(outer.str(), std::string("\xa2\x01\x03\x08\x96\x01", 6));
}

TEST(ZipWriter, ReadsBackWithAlignedDataAndCheckedCrcs) {
  ZipWriter zip(64);
  zip.add("a/first", "hello");
  zip.add("a/second/longer_name", std::string(1000, 'x'));
  zip.add("empty", "");
  const std::string archive_bytes = zip.finish();
  const humanoid::ZipArchive archive(bytes_of(archive_bytes), "test.zip");
  ASSERT_EQ(archive.entries().size(), 3u);
  EXPECT_EQ(entry_text(archive, "a/first"), "hello");  // extract checks the CRC
  EXPECT_EQ(entry_text(archive, "a/second/longer_name"), std::string(1000, 'x'));
  EXPECT_EQ(entry_text(archive, "empty"), "");
  for (const humanoid::ZipEntry& entry : archive.entries()) {
    EXPECT_EQ(entry.method, 0) << entry.name;
    EXPECT_EQ(data_offset(archive_bytes, entry) % 64, 0u) << entry.name;
  }
  EXPECT_EQ(zip.finish(), archive_bytes);  // fixed timestamps: the same bytes every time
  EXPECT_THROW(zip.add("a/first", "again"), std::invalid_argument);
}

TEST(NpzWriter, WritesWhatNumpyFormatOneSays) {
  const std::string npy = npy_bytes("<f4", {2, 3}, std::string(24, '\0'));
  EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t header = static_cast<unsigned char>(npy[8]) | static_cast<size_t>(npy[9]) << 8;
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(npy[10 + header - 1], '\n');
  EXPECT_NE(npy.find("'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }"),
            std::string::npos);
  EXPECT_NE(npy_bytes("<i8", {4}, std::string(32, '\0')).find("'shape': (4,), }"),
            std::string::npos);

  NpzWriter npz;
  const std::vector<float> values = {1.5f, -2.0f, 3.25f, 0.0f, 1e-8f, 7.0f};
  const std::vector<int64_t> phases = {0, 4, 2};
  npz.add("level1_encoder.mean", {2, 3}, std::span<const float>(values));
  npz.add("level2_decoder.phase", {3}, std::span<const int64_t>(phases));
  EXPECT_THROW(npz.add("short", {4}, std::span<const float>(values)), std::invalid_argument);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("mpyr_nn_export_formats_" + std::to_string(::getpid()) + ".npz");
  npz.save(path);
  const std::string file_bytes = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::filesystem::remove(path);
  const humanoid::ZipArchive archive(bytes_of(file_bytes), "test.npz");
  const humanoid::NpyArray mean = humanoid::read_npz_array(archive, "level1_encoder.mean");
  EXPECT_EQ(mean.descr, "<f4");
  EXPECT_EQ(mean.shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(mean.data, std::vector<double>(values.begin(), values.end()));
  EXPECT_NE(archive.find("level2_decoder.phase.npy"), nullptr);  // the reader takes floats only
}

TEST(TorchStateDict, HoldsPickleStoragesAndVersion) {
  const std::vector<StateDictTensor> tensors = {{"layers.0.weight", {2, 2}, {1, 2, 3, 4}},
                                                {"layers.0.bias", {2}, {5, 6}},
                                                {"scalar", {}, {7}}};
  const std::string file = torch_state_dict_bytes(tensors);
  const humanoid::ZipArchive archive(bytes_of(file), "state.pt");
  ASSERT_EQ(archive.entries().size(), 5u);
  EXPECT_EQ(archive.entries().front().name, "archive/data.pkl");  // torch reads the top folder
  EXPECT_EQ(entry_text(archive, "archive/version"), "3\n");
  const std::string pickle = entry_text(archive, "archive/data.pkl");
  EXPECT_EQ(pickle.substr(0, 2), "\x80\x02");  // protocol 2
  EXPECT_EQ(pickle.back(), '.');               // STOP
  for (const char* needed : {"collections\nOrderedDict\n", "torch._utils\n_rebuild_tensor_v2\n",
                             "torch\nFloatStorage\n", "layers.0.weight", "layers.0.bias", "cpu"})
    EXPECT_NE(pickle.find(needed), std::string::npos) << needed;
  const std::string weight = entry_text(archive, "archive/data/0");
  ASSERT_EQ(weight.size(), 16u);
  float first = 0.0f, last = 0.0f;
  std::memcpy(&first, weight.data(), 4);
  std::memcpy(&last, weight.data() + 12, 4);
  EXPECT_EQ(first, 1.0f);
  EXPECT_EQ(last, 4.0f);
  for (const humanoid::ZipEntry& entry : archive.entries())
    EXPECT_EQ(data_offset(file, entry) % 64, 0u) << entry.name;
  const std::vector<StateDictTensor> bad = {{"w", {3}, {1, 2}}};
  EXPECT_THROW(torch_state_dict_bytes(bad), std::invalid_argument);
  const std::vector<StateDictTensor> twice = {{"w", {1}, {1}}, {"w", {1}, {2}}};
  EXPECT_THROW(torch_state_dict_bytes(twice), std::invalid_argument);
}

TEST(ExportLayers, UseOneLayoutForBothFormats) {
  Mlp<float> mlp(MlpConfig{{3, 4, 2}, Activation::SiLU, Activation::Tanh});
  mlp.init(5);
  std::vector<StateDictTensor> state;
  append_state_dict(state, mlp, "mlp.");
  ASSERT_EQ(state.size(), 4u);
  EXPECT_EQ(state[0].name, "mlp.layers.0.weight");
  EXPECT_EQ(state[0].shape, (std::vector<int64_t>{4, 3}));          // nn.Linear's [out, in]
  EXPECT_EQ(state[0].values[1 * 3 + 2], mlp.weight(0)[2 * 4 + 1]);  // W^T[o][i] = W[i][o]
  EXPECT_EQ(state[3].name, "mlp.layers.1.bias");

  OnnxGraph graph;
  graph.name = "g";
  const std::string out = add_onnx_mlp(graph, mlp, "mlp.", "x", "y");
  EXPECT_EQ(out, "y");
  std::vector<std::string> ops;
  for (const OnnxNode& node : graph.nodes) ops.push_back(node.op_type);
  EXPECT_EQ(ops, (std::vector<std::string>{"Gemm", "Sigmoid", "Mul", "Gemm", "Tanh"}));
  EXPECT_EQ(graph.nodes.back().outputs, (std::vector<std::string>{"y"}));
  ASSERT_EQ(graph.initializers.size(), 4u);
  EXPECT_EQ(graph.initializers[0].name, state[0].name);
  EXPECT_EQ(graph.initializers[0].dims, state[0].shape);
  EXPECT_EQ(graph.initializers[0].raw,
            std::string(reinterpret_cast<const char*>(state[0].values.data()), 12 * sizeof(float)));
  EXPECT_THROW(graph.constant(OnnxTensor::floats("mlp.layers.0.bias", {1}, state[1].values)),
               std::invalid_argument);
  // ModelProto starts with ir_version (field 1, varint 7).
  EXPECT_EQ(onnx_model_bytes(graph, {}).substr(0, 2), std::string("\x08\x07", 2));
}

}  // namespace
}  // namespace mpyr::nn
