// The pyramid checkpoint: a saved pyramid loads back with the same spec, sizes, activations and
// outputs; loading names the tensor for another format version, a mismatched spec or activation.
#include "pyramid/pyramid_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "nn/random.hpp"
#include "nn/state_io.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::pyramid {
namespace {

LevelSpec small_spec() {
  LevelSpec spec;
  spec.latent_dim = 4;
  spec.output_dim = 5;
  spec.proprio_dim = 6;
  spec.goal_dim = kReferenceColumns;  // one reference frame
  return spec;
}

PyramidModel small_pyramid() {
  PyramidModel model;
  LatentLevel level(small_spec(), LevelSizes{{8}, {7}, {9, 5}});
  level.init(7);
  std::vector<float> rows(20 * (6 + kReferenceColumns));
  nn::Random random(3);
  for (float& v : rows) v = static_cast<float>(random.normal());
  level.update_statistics(rows.data(), 20);
  model.add_level(std::move(level));
  return model;
}

std::vector<float> outputs(LatentLevel& level) {
  const LevelSpec& s = level.spec();
  std::vector<float> in(static_cast<size_t>(2 * s.decoder_input()), 0.25f),
      enc(2 * static_cast<size_t>(s.encoder_input()), -0.5f);
  std::vector<float> out;
  const float* d = level.decoder().infer(in.data(), 2);
  out.insert(out.end(), d, d + 2 * s.output_dim);
  const float* e = level.encoder().infer(enc.data(), 2);
  out.insert(out.end(), e, e + 4 * s.latent_dim);
  const float* p = level.prior().infer(enc.data(), 2);
  out.insert(out.end(), p, p + 4 * s.latent_dim);
  return out;
}

TEST(PyramidModel, RoundTripsThroughOneFile) {
  PyramidModel model = small_pyramid();
  const std::filesystem::path path =
      mpyr::testing::temp_path("mpyr_pyramid_model_test", "round_trip.ckpt");
  model.save(path);
  PyramidModel loaded = PyramidModel::load(path);
  ASSERT_EQ(loaded.num_levels(), 1);
  const LevelSpec& a = model.level(1).spec();
  const LevelSpec& b = loaded.level(1).spec();
  EXPECT_EQ(b.latent_dim, a.latent_dim);
  EXPECT_EQ(b.output_dim, a.output_dim);
  EXPECT_EQ(b.goal_dim, a.goal_dim);
  EXPECT_EQ(loaded.level(1).decoder().config().sizes, model.level(1).decoder().config().sizes);
  EXPECT_EQ(outputs(loaded.level(1)), outputs(model.level(1)));
  EXPECT_EQ(loaded.level(1).normalizer().count(), 20.0);
  std::filesystem::remove(path);
}

TEST(PyramidModel, RefusesAnotherFormatVersion) {
  nn::Checkpoint checkpoint;
  small_pyramid().save(checkpoint);
  const double future = PyramidModel::kFormat + 1;
  checkpoint.put("pyramid.format", {1}, std::span<const double>(&future, 1));
  try {
    PyramidModel::load(checkpoint);
    FAIL() << "a future format loaded";
  } catch (const nn::CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("pyramid.format"), std::string::npos) << error.what();
  }
}

TEST(PyramidModel, RefusesNetworksThatDoNotFitTheSpec) {
  nn::Checkpoint checkpoint;
  small_pyramid().save(checkpoint);
  std::vector<double> spec(9);
  checkpoint.get("pyramid.l1.spec", {9}, std::span<double>(spec));
  spec[4] = 11;  // output_dim
  checkpoint.put("pyramid.l1.spec", {9}, std::span<const double>(spec));
  EXPECT_THROW(PyramidModel::load(checkpoint), nn::CheckpointError);
}

TEST(PyramidModel, RefusesAnotherActivation) {
  nn::Checkpoint checkpoint;
  small_pyramid().save(checkpoint);
  LatentLevel level(small_spec(), LevelSizes{{8}, {7}, {9, 5}});
  nn::Mlp<float> tanh_decoder(
      {level.decoder().config().sizes, nn::Activation::Tanh, nn::Activation::Identity});
  try {
    nn::load_mlp(checkpoint, "pyramid.l1.decoder", tanh_decoder);
    FAIL() << "a SiLU network loaded into a tanh one";
  } catch (const nn::CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("pyramid.l1.decoder.activation"), std::string::npos)
        << error.what();
  }
}

TEST(PyramidModel, LevelsAreAddedBottomUp) {
  PyramidModel model;
  LevelSpec spec = small_spec();
  spec.level = 2;
  EXPECT_THROW(model.add_level(LatentLevel(spec, LevelSizes{{8}, {7}, {9}})),
               std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::pyramid
