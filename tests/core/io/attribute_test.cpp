#include "core/io/attribute.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/dataset.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

TEST(Attribute, EveryKindRoundTripsOnFileGroupAndDataset) {
  const test::ScratchDir dir;
  const std::string config = "[env]\nfleet = 4\n# caf\xC3\xA9\n" + std::string(100000, 'x');
  {
    File file = File::create(dir / "a.h5");
    write_string_attr(file, "config", config);
    write_int_attr(file, "seed", std::numeric_limits<std::int64_t>::min());
    write_double_attr(file, "wall_s", 12.625);
    const Group summary = create_group(file, "eval/summary");
    write_double_attr(summary, "return_mean", -0.5);
    const std::vector<float> values = {1, 2};
    write_array<float>(file, "weights", values.data(), {2});
    write_string_attr(open_dataset(file, "weights"), "unit", "");
    file.close();
  }
  const File file = File::open_read_only(dir / "a.h5");
  EXPECT_EQ(read_string_attr(file, "config"), config);
  EXPECT_EQ(read_int_attr(file, "seed"), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(read_double_attr(file, "wall_s"), 12.625);
  EXPECT_EQ(read_double_attr(file, "seed"),
            static_cast<double>(std::numeric_limits<std::int64_t>::min()));
  EXPECT_EQ(read_double_attr(open_group(file, "eval/summary"), "return_mean"), -0.5);
  EXPECT_EQ(read_string_attr(open_dataset(file, "weights"), "unit"), "");
  EXPECT_EQ(list_attrs(file), (std::vector<std::string>{"config", "seed", "wall_s"}));
  EXPECT_TRUE(has_attr(file, "seed"));
  EXPECT_FALSE(has_attr(file, "threads"));
}

TEST(Attribute, WritingAgainReplacesTheValueAndItsKind) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  write_int_attr(file, "episodes", 10);
  write_int_attr(file, "episodes", 20);
  EXPECT_EQ(read_int_attr(file, "episodes"), 20);
  write_string_attr(file, "episodes", "many");
  EXPECT_EQ(read_string_attr(file, "episodes"), "many");
  EXPECT_EQ(list_attrs(file).size(), 1u);
}

TEST(Attribute, MissingOrWrongKindIsARunErrorNamingTheAttribute) {
  const test::ScratchDir dir;
  File file = File::create(dir / "a.h5");
  write_double_attr(file, "kl", 0.01);
  write_string_attr(file, "algorithm", "ppo");
  try {
    read_int_attr(file, "kl");
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("attribute 'kl'"), std::string::npos) << message;
    EXPECT_NE(message.find("a.h5:/"), std::string::npos) << message;
    EXPECT_NE(message.find("float64"), std::string::npos) << message;
  }
  EXPECT_THROW(read_double_attr(file, "algorithm"), RunError);
  EXPECT_THROW(read_string_attr(file, "kl"), RunError);
  EXPECT_THROW(read_string_attr(file, "absent"), RunError);
}

}  // namespace
}  // namespace uavmarl::h5
