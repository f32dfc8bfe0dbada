// The field codec (core/checkpoint/field_codec.h): a struct's field list splits it into an
// int64 row and a float64 row with named columns, round-trips it exactly, and refuses a
// stored integer its field cannot hold.
#include "core/checkpoint/field_codec.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {
namespace {

enum class Colour : int8_t { kRed = 0, kBlue = 1 };

struct Sample {
  int count = 0;
  bool flag = false;
  Colour colour = Colour::kRed;
  double level = 0.0;
  uint32_t stamp = 0;
  int64_t total = 0;
};

constexpr auto kSampleFields = [](auto& s, auto&& visit) {
  visit("count", s.count);
  visit("flag", s.flag);
  visit("colour", s.colour);
  visit("level", s.level);
  visit("stamp", s.stamp);
  visit("total", s.total);
};

struct Refused : std::runtime_error {
  explicit Refused(int64_t v) : std::runtime_error(std::to_string(v)), value(v) {}
  int64_t value;
};
const auto kRefuse = [](int64_t value) { throw Refused(value); };

TEST(FieldCodec, ColumnsFollowTheListSplitIntoIntegersAndReals) {
  const auto columns = checkpoint::field_columns<Sample>(kSampleFields);
  EXPECT_EQ(columns.counts, "count,flag,colour,stamp,total");
  EXPECT_EQ(columns.reals, "level");
  EXPECT_EQ(columns.count_width, 5);
  EXPECT_EQ(columns.real_width, 1);
}

TEST(FieldCodec, RoundTripsEveryFieldExactly) {
  const Sample in{-7, true, Colour::kBlue, 0.1 + 0.2, 4000000000u, int64_t{1} << 40};
  std::vector<int64_t> counts(5);
  std::vector<double> reals(1);
  checkpoint::pack_fields(in, kSampleFields, counts.data(), reals.data());
  Sample out;
  checkpoint::unpack_fields(out, kSampleFields, counts.data(), reals.data(), kRefuse);
  EXPECT_EQ(out.count, in.count);
  EXPECT_EQ(out.flag, in.flag);
  EXPECT_EQ(out.colour, in.colour);
  EXPECT_EQ(out.level, in.level);
  EXPECT_EQ(out.stamp, in.stamp);
  EXPECT_EQ(out.total, in.total);
}

TEST(FieldCodec, RefusesAStoredIntegerItsFieldCannotHold) {
  const std::vector<double> reals = {0.0};
  const auto refused = [&](std::vector<int64_t> counts) {
    Sample out;
    try {
      checkpoint::unpack_fields(out, kSampleFields, counts.data(), reals.data(), kRefuse);
    } catch (const Refused& r) {
      return r.value;
    }
    return int64_t{-1};
  };
  EXPECT_EQ(refused({int64_t{1} << 33, 0, 0, 0, 0}), int64_t{1} << 33);  // int
  EXPECT_EQ(refused({0, 2, 0, 0, 0}), 2);                                // bool
  EXPECT_EQ(refused({0, 0, 300, 0, 0}), 300);                            // enum of int8
  EXPECT_EQ(refused({0, 0, 0, -1, 0}), -1);                              // uint32
  EXPECT_EQ(refused({1, 1, 1, 1, 1}), -1);                               // all fit
}

TEST(FieldCodec, TheSimulatorsListsNameEveryStoredField) {
  const auto uav =
      checkpoint::field_columns<Uav>([](auto& s, auto&& v) { for_each_uav_field(s, v); });
  EXPECT_EQ(uav.counts, "x,y,payload,task_id,grounded,delivered,last_move");
  EXPECT_EQ(uav.reals, "battery_wh");
  const auto task =
      checkpoint::field_columns<Task>([](auto& s, auto&& v) { for_each_task_field(s, v); });
  EXPECT_EQ(task.count_width, 10);
  EXPECT_EQ(task.real_width, 0);
}

}  // namespace
}  // namespace uavmarl
