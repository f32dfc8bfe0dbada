// The scan before parsing a request body and the bounded description of a client's value
// (core/serve/json_guard.h).
#include "core/serve/json_guard.h"

#include <gtest/gtest.h>

namespace uavmarl {
namespace {

using nlohmann::json;

TEST(JsonGuard, AdmitsTheApiBodies) {
  EXPECT_FALSE(json_shape_problem(R"({"action": "step", "steps": 3})"));
  EXPECT_FALSE(json_shape_problem(R"({"clinic": "A \"[{\" B", "urgency": "urgent"})"));
  EXPECT_FALSE(
      json_shape_problem(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']')));
}

TEST(JsonGuard, RefusesDepthValuesAndNul) {
  const std::string deep =
      std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  EXPECT_NE(json_shape_problem(deep)->find("deeper than 16"), std::string::npos);
  std::string many = "[0";
  for (size_t i = 0; i < kMaxJsonValues; ++i) many += ",0";
  EXPECT_NE(json_shape_problem(many + "]")->find("more than 1024"), std::string::npos);
  EXPECT_NE(json_shape_problem(std::string("{}\0x", 4))->find("NUL"), std::string::npos);
  // Inside a string, brackets and commas are text; an escaped quote does not end it.
  EXPECT_FALSE(
      json_shape_problem("[\"" + std::string(100, '[') + "\\\"" + std::string(2000, ',') + "\"]"));
}

TEST(JsonGuard, DescribesValuesWithinABoundedLength) {
  EXPECT_EQ(describe_json_value(json::array({1, 2})), "an array of 2 values");
  EXPECT_EQ(describe_json_value(json::object({{"a", 1}})), "an object of 1 field");
  EXPECT_EQ(describe_json_value(json("ab")), "the string \"ab\"");
  EXPECT_EQ(describe_json_value(json(2.5)), "2.5");
  const std::string long_text = describe_json_value(json(std::string(5000, 'x')));
  EXPECT_LT(long_text.size(), 80u);
  EXPECT_NE(long_text.find("(5000 bytes)"), std::string::npos);
  // A cut never splits a UTF-8 character: the message goes out as JSON.
  std::string accents;
  for (int i = 0; i < 60; ++i) accents += "\xc3\xa9";
  EXPECT_NO_THROW(json(describe_json_value(json(accents))).dump());
  EXPECT_NO_THROW(json(quoted_text(std::string("x") + accents)).dump());
}

}  // namespace
}  // namespace uavmarl
