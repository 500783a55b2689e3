// Checkpoint round trips and every failure mode: truncation, corruption, shape mismatch,
// missing tensors; errors must name the tensor.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"
#include "nn/state_io.hpp"

namespace mpyr::nn {
namespace {

namespace fs = std::filesystem;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("mpyr_nn_checkpoint_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::vector<char> read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::string load_error(const fs::path& path) {
    try {
      Checkpoint::load(path);
    } catch (const CheckpointError& error) {
      return error.what();
    }
    return "";
  }
  Checkpoint sample() {
    Checkpoint checkpoint;
    const std::vector<float> weights = {1, 2, 3, 4, 5, 6};
    const std::vector<double> stats = {0.25, -8};
    checkpoint.put("actor.w0", {2, 3}, std::span<const float>(weights));
    checkpoint.put("norm.mean", {2}, std::span<const double>(stats));
    return checkpoint;
  }

  fs::path directory_;
};

TEST_F(CheckpointTest, RoundTripKeepsNamesShapesAndValues) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  const Checkpoint loaded = Checkpoint::load(path);
  ASSERT_EQ(loaded.tensors().size(), 2u);
  std::vector<float> weights(6);
  loaded.get("actor.w0", {2, 3}, std::span<float>(weights));
  EXPECT_EQ(weights, (std::vector<float>{1, 2, 3, 4, 5, 6}));
  std::vector<double> stats(2);
  loaded.get("norm.mean", {2}, std::span<double>(stats));
  EXPECT_EQ(stats, (std::vector<double>{0.25, -8}));
  // Atomic write leaves no temp file behind.
  for (const auto& entry : fs::directory_iterator(directory_))
    EXPECT_EQ(entry.path().filename(), "a.ckpt");
}

TEST_F(CheckpointTest, SaveReplacesAnExistingFile) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  Checkpoint second;
  const std::vector<float> one = {7};
  second.put("only", {1}, std::span<const float>(one));
  second.save(path);
  EXPECT_EQ(Checkpoint::load(path).tensors().size(), 1u);
}

TEST_F(CheckpointTest, TruncatedFileNamesTheTensor) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  const std::vector<char> bytes = read(path);
  // Cut inside actor.w0's data (header 16 + entry header 4 + 8 + 4 + 4 + 16 + 8 + 8 = 68).
  write(path, std::vector<char>(bytes.begin(), bytes.begin() + 75));
  const std::string error = load_error(path);
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  EXPECT_NE(error.find("actor.w0"), std::string::npos) << error;
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  // Every other cut fails with some CheckpointError too, never a crash.
  for (size_t cut = 0; cut < bytes.size(); ++cut) {
    write(path, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<long>(cut)));
    EXPECT_FALSE(load_error(path).empty()) << "cut at " << cut;
  }
}

TEST_F(CheckpointTest, CorruptDataNamesTheTensor) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  std::vector<char> bytes = read(path);
  bytes[bytes.size() - 8 - 3] ^= 0x40;  // inside norm.mean's data
  write(path, bytes);
  const std::string error = load_error(path);
  EXPECT_NE(error.find("corrupt"), std::string::npos) << error;
  EXPECT_NE(error.find("norm.mean"), std::string::npos) << error;
}

// Found by the parser fuzzer (tests/fuzz): a corrupt shape and byte count that agree with each
// other must not make the reader allocate what the file does not hold, nor wrap around 2^64.
TEST_F(CheckpointTest, HugeOrOverflowingSizesAreRefusedBeforeAllocating) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  const std::vector<char> good = read(path);
  // actor.w0's entry: dims at offsets 36 and 44, data byte count at 52 (see the truncation test).
  auto patched = [&](int64_t dim0, int64_t dim1, uint64_t data_bytes) {
    std::vector<char> bytes = good;
    std::memcpy(bytes.data() + 36, &dim0, 8);
    std::memcpy(bytes.data() + 44, &dim1, 8);
    std::memcpy(bytes.data() + 52, &data_bytes, 8);
    write(path, bytes);
    return load_error(path);
  };
  const int64_t big = int64_t{1} << 40;
  const std::string huge = patched(big, 3, static_cast<uint64_t>(big) * 3 * 4);  // 12 TiB claimed
  EXPECT_NE(huge.find("truncated in the data of tensor 'actor.w0'"), std::string::npos) << huge;
  // 2^40 x 2^40 floats is 2^82 bytes, which wraps to 0 in 64 bits.
  const std::string wrapped = patched(big, big, 0);
  EXPECT_NE(wrapped.find("0 data bytes do not match shape"), std::string::npos) << wrapped;
}

TEST_F(CheckpointTest, CorruptNameIsCaughtByTheFileChecksum) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  std::vector<char> bytes = read(path);
  bytes[20] = 'X';  // first character of "actor.w0"
  write(path, bytes);
  EXPECT_NE(load_error(path).find("checksum"), std::string::npos);
}

TEST_F(CheckpointTest, BadMagicAndVersion) {
  const fs::path path = directory_ / "a.ckpt";
  sample().save(path);
  std::vector<char> bytes = read(path);
  std::vector<char> wrong_magic = bytes;
  wrong_magic[0] = 'X';
  write(path, wrong_magic);
  EXPECT_NE(load_error(path).find("magic"), std::string::npos);
  bytes[8] = 9;
  write(path, bytes);
  EXPECT_NE(load_error(path).find("version 9"), std::string::npos);
  EXPECT_NE(load_error(directory_ / "missing.ckpt").find("cannot open"), std::string::npos);
}

TEST_F(CheckpointTest, ShapeDtypeAndMissingTensorErrors) {
  const Checkpoint checkpoint = sample();
  std::vector<float> out(6);
  try {
    checkpoint.get("actor.w0", {3, 2}, std::span<float>(out));
    FAIL() << "shape mismatch not detected";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("'actor.w0' has shape [2, 3], expected [3, 2]"),
              std::string::npos)
        << error.what();
  }
  std::vector<double> wrong_type(6);
  EXPECT_THROW(checkpoint.get("actor.w0", {2, 3}, std::span<double>(wrong_type)), CheckpointError);
  try {
    checkpoint.get("critic.w0", {2, 3}, std::span<float>(out));
    FAIL() << "missing tensor not detected";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("no tensor 'critic.w0'"), std::string::npos);
  }
  Checkpoint bad;
  const std::vector<float> five(5);
  EXPECT_THROW(bad.put("x", {2, 3}, std::span<const float>(five)), std::invalid_argument);
}

TEST_F(CheckpointTest, MlpAdamAndNormalizerRoundTrip) {
  Mlp<float> mlp({{4, 6, 2}});
  mlp.init(3);
  Adam<float> adam(static_cast<int64_t>(mlp.parameters().size()));
  std::vector<float> grads(mlp.parameters().size(), 0.1f);
  adam.step(mlp.parameters(), grads, 1e-3);
  RunningNormalizer normalizer(2);
  const std::vector<float> rows = {1, 2, 3, 5};
  normalizer.update(rows.data(), 2);
  Checkpoint checkpoint;
  save_mlp(checkpoint, "decoder", mlp);
  save_adam(checkpoint, "decoder.adam", adam);
  save_normalizer(checkpoint, "decoder.obs", normalizer);
  const fs::path path = directory_ / "state.ckpt";
  checkpoint.save(path);
  const Checkpoint loaded = Checkpoint::load(path);

  Mlp<float> restored({{4, 6, 2}});
  load_mlp(loaded, "decoder", restored);
  for (int layer = 0; layer < mlp.num_layers(); ++layer) {
    EXPECT_TRUE(std::equal(mlp.weight(layer),
                           mlp.weight(layer) + mlp.layer_in(layer) * mlp.layer_out(layer),
                           restored.weight(layer)));
    EXPECT_TRUE(
        std::equal(mlp.bias(layer), mlp.bias(layer) + mlp.layer_out(layer), restored.bias(layer)));
  }
  Adam<float> restored_adam(static_cast<int64_t>(mlp.parameters().size()));
  load_adam(loaded, "decoder.adam", restored_adam);
  EXPECT_EQ(restored_adam.steps(), 1);
  EXPECT_TRUE(std::equal(adam.second_moment().begin(), adam.second_moment().end(),
                         restored_adam.second_moment().begin()));
  RunningNormalizer restored_normalizer(2);
  load_normalizer(loaded, "decoder.obs", restored_normalizer);
  EXPECT_EQ(restored_normalizer.count(), 2.0);
  EXPECT_EQ(restored_normalizer.variance(), normalizer.variance());

  Mlp<float> wider({{4, 7, 2}});
  try {
    load_mlp(loaded, "decoder", wider);
    FAIL() << "mismatched MLP loaded";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("decoder.w0"), std::string::npos);
  }
}

}  // namespace
}  // namespace mpyr::nn
