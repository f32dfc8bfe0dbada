#include "core/io/array.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/error.h"
#include "core/io/file.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

template <class T>
class ArrayRoundTrip : public ::testing::Test {};

using ArrayTypes = ::testing::Types<std::int8_t, std::int16_t, std::int32_t, std::int64_t,
                                    std::uint8_t, std::uint64_t, float, double>;
TYPED_TEST_SUITE(ArrayRoundTrip, ArrayTypes);

TYPED_TEST(ArrayRoundTrip, ThreeDimensionsKeepShapeAndValues) {
  const test::ScratchDir dir;
  const std::vector<hsize_t> dims = {50, 7, 2};  // [T, N, 2], like trajectory positions
  std::vector<TypeParam> values(50 * 7 * 2);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<TypeParam>(i % 100);
  {
    File file = File::create(dir / "a.h5");
    write_array<TypeParam>(file, "eval/trajectories/0/positions",
                           std::span<const TypeParam>(values), dims);
  }
  const File file = File::open_read_only(dir / "a.h5");
  const Array<TypeParam> read = read_array<TypeParam>(file, "eval/trajectories/0/positions");
  EXPECT_EQ(read.dims, dims);
  EXPECT_EQ(read.data, values);
}

TEST(Array, ZeroLengthAndScalarShapesRoundTrip) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  write_array<float>(file, "rewards", nullptr, {0, 4});
  const double scalar = 2.5;
  write_array<double>(file, "lr", &scalar, {});

  const Array<float> empty = read_array<float>(file, "rewards");
  EXPECT_EQ(empty.dims, (std::vector<hsize_t>{0, 4}));
  EXPECT_TRUE(empty.data.empty());
  const Array<double> read_scalar = read_array<double>(file, "lr");
  EXPECT_TRUE(read_scalar.dims.empty());
  EXPECT_EQ(read_scalar.data, (std::vector<double>{2.5}));
}

TEST(Array, LargeArrayIsSplitIntoChunks) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  std::vector<float> weights(512 * 1024);
  std::iota(weights.begin(), weights.end(), 0.0f);
  write_array<float>(file, "train/checkpoint/w", weights.data(), {512, 1024});
  EXPECT_EQ(read_array<float>(file, "train/checkpoint/w").data, weights);
}

TEST(Array, ReadingAsAnotherElementTypeIsARunError) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  const std::vector<std::int16_t> positions = {1, 2, 3};
  write_array<std::int16_t>(file, "positions", positions.data(), {3});
  EXPECT_THROW(read_array<float>(file, "positions"), RunError);
  EXPECT_THROW(read_array<std::int32_t>(file, "positions"), RunError);
  EXPECT_THROW(read_array<std::uint16_t>(file, "positions"), RunError);
}

TEST(Array, SpanOfTheWrongSizeIsRejected) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  const std::vector<double> values = {1, 2, 3};
  EXPECT_THROW(write_array<double>(file, "x", std::span<const double>(values), {2, 2}),
               std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::h5
