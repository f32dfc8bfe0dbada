#include "core/checkpoint/parameter_io.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/nn/init.h"
#include "core/nn/mlp.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::nn {
namespace {

using test::ScratchDir;

template <class S>
void fill(ParameterSet<S>& params, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t i = 0; i < params.size(); ++i) fill_normal<S>(rng, params[i].value);
}

template <class S>
class ParameterRoundTrip : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ParameterRoundTrip, Scalars);

TYPED_TEST(ParameterRoundTrip, ValuesComeBackBitForBit) {
  using S = TypeParam;
  const ScratchDir dir;
  ParameterSet<S> saved;
  Mlp<S> actor(saved, "actor", MlpSpec{6, {8, 4}, 5});
  fill(saved, 1);
  {
    h5::File file = h5::File::create(dir / "ckpt.h5");
    save_parameters(h5::require_group(file, "train/checkpoint/params"), saved);
  }
  ParameterSet<S> loaded;
  Mlp<S> other(loaded, "actor", MlpSpec{6, {8, 4}, 5});
  const h5::File file = h5::File::open_read_only(dir / "ckpt.h5");
  load_parameters(h5::open_group(file, "train/checkpoint/params"), loaded);
  for (std::size_t i = 0; i < saved.size(); ++i) {
    EXPECT_EQ(loaded[i].value, saved[i].value) << saved[i].name;
  }
}

TYPED_TEST(ParameterRoundTrip, AdamStateComesBackBitForBit) {
  using S = TypeParam;
  const ScratchDir dir;
  ParameterSet<S> params;
  Mlp<S> net(params, "net", MlpSpec{3, {4}, 2});
  fill(params, 2);
  Adam<S> adam(params);
  for (int step = 0; step < 3; ++step) {
    for (std::size_t i = 0; i < params.size(); ++i) params[i].grad.setConstant(S(0.1) * step);
    adam.step(1e-3);
  }
  {
    h5::File file = h5::File::create(dir / "ckpt.h5");
    save_adam_state(h5::require_group(file, "optimizer"), adam);
  }
  ParameterSet<S> params2;
  Mlp<S> net2(params2, "net", MlpSpec{3, {4}, 2});
  Adam<S> restored(params2);
  const h5::File file = h5::File::open_read_only(dir / "ckpt.h5");
  load_adam_state(h5::open_group(file, "optimizer"), restored);
  EXPECT_EQ(restored.step_count(), 3);
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(restored.exp_avg(i), adam.exp_avg(i));
    EXPECT_EQ(restored.exp_avg_sq(i), adam.exp_avg_sq(i));
  }
}

TEST(ParameterIo, TensorsAreRowMajorOutByInAsNumpyReadsThem) {
  const ScratchDir dir;
  ParameterSet<float> params;
  Parameter<float>& w = params.add("pi/weight", 2, 3);
  w.value << 1, 2, 3, 4, 5, 6;
  h5::File file = h5::File::create(dir / "ckpt.h5");
  save_parameters(file, params);
  const h5::Array<float> array = h5::read_array<float>(file, "pi/weight");
  EXPECT_EQ(array.dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(array.data, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}

TEST(ParameterIo, SavingAgainOverwritesInPlace) {
  const ScratchDir dir;
  ParameterSet<float> params;
  params.add("w", 2, 2).value.setConstant(1.0f);
  h5::File file = h5::File::create(dir / "ckpt.h5");
  save_parameters(file, params);
  params[0].value.setConstant(2.0f);
  save_parameters(file, params);
  ParameterSet<float> loaded;
  loaded.add("w", 2, 2);
  load_parameters(file, loaded);
  EXPECT_EQ(loaded[0].value, Matrix<float>::Constant(2, 2, 2.0f));
}

std::string load_error(const std::filesystem::path& path, ParameterSet<float>& params) {
  const h5::File file = h5::File::open_read_only(path);
  try {
    load_parameters(h5::open_group(file, "params"), params);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterIo, AnotherNetworkShapeIsAUsageErrorNamingTensorAndShapes) {
  const ScratchDir dir;
  {
    ParameterSet<float> saved;
    Mlp<float> actor(saved, "actor", MlpSpec{48, {16}, 5});  // 8 UAVs' observation size
    h5::File file = h5::File::create(dir / "ckpt.h5");
    save_parameters(h5::require_group(file, "params"), saved);
  }
  ParameterSet<float> loaded;
  Mlp<float> actor(loaded, "actor", MlpSpec{60, {16}, 5});  // another fleet size
  actor.layer(1).weight().value.setConstant(7.0f);
  const std::string message = load_error(dir / "ckpt.h5", loaded);
  EXPECT_NE(message.find("'actor/0/weight'"), std::string::npos) << message;
  EXPECT_NE(message.find("has shape [16, 48]"), std::string::npos) << message;
  EXPECT_NE(message.find("expected [16, 60]"), std::string::npos) << message;
  // Nothing was copied, not even the tensors that did match.
  EXPECT_EQ(actor.layer(1).weight().value, Matrix<float>::Constant(5, 16, 7.0f));
}

TEST(ParameterIo, AMissingTensorIsAUsageErrorNamingIt) {
  const ScratchDir dir;
  {
    ParameterSet<float> saved;
    Mlp<float> actor(saved, "actor", MlpSpec{4, {3}, 2});
    h5::File file = h5::File::create(dir / "ckpt.h5");
    save_parameters(h5::require_group(file, "params"), saved);
  }
  ParameterSet<float> loaded;
  Mlp<float> actor(loaded, "actor", MlpSpec{4, {3}, 2});
  Mlp<float> critic(loaded, "critic", MlpSpec{4, {3}, 1});
  const std::string message = load_error(dir / "ckpt.h5", loaded);
  EXPECT_NE(message.find("no tensor 'critic/0/weight'"), std::string::npos) << message;
  EXPECT_NE(message.find("[3, 4]"), std::string::npos) << message;
}

TEST(ParameterIo, AnotherElementTypeIsARunError) {
  const ScratchDir dir;
  ParameterSet<double> saved;
  saved.add("w", 2, 2);
  h5::File file = h5::File::create(dir / "ckpt.h5");
  save_parameters(file, saved);
  ParameterSet<float> loaded;
  loaded.add("w", 2, 2);
  EXPECT_THROW(load_parameters(file, loaded), RunError);
}

TEST(ParameterIo, AGroupWithoutAdamStateIsAUsageError) {
  const ScratchDir dir;
  ParameterSet<float> params;
  params.add("w", 1, 1);
  Adam<float> adam(params);
  h5::File file = h5::File::create(dir / "ckpt.h5");
  EXPECT_THROW(load_adam_state(h5::require_group(file, "optimizer"), adam), UsageError);
}

}  // namespace
}  // namespace uavmarl::nn
