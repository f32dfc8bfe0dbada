#include "core/config/value_text.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"

namespace uavmarl::config {
namespace {

std::int64_t count_of(std::string_view text) {
  const auto parsed = parse_count(text);
  EXPECT_TRUE(parsed.ok()) << text << ": " << parsed.problem;
  return parsed.value;
}

TEST(ParseCount, AcceptsPlainExponentAndSuffixForms) {
  EXPECT_EQ(count_of("2000000"), 2000000);
  EXPECT_EQ(count_of("2e6"), 2000000);
  EXPECT_EQ(count_of("2E6"), 2000000);
  EXPECT_EQ(count_of("2M"), 2000000);
  EXPECT_EQ(count_of("500k"), 500000);
  EXPECT_EQ(count_of("500K"), 500000);
  EXPECT_EQ(count_of("1.5M"), 1500000);
  EXPECT_EQ(count_of("2.5e3"), 2500);
  EXPECT_EQ(count_of("3G"), 3000000000);
  EXPECT_EQ(count_of("0"), 0);
  EXPECT_EQ(count_of("+7"), 7);
  EXPECT_EQ(count_of("-3"), -3);
  EXPECT_EQ(count_of("1200e-2"), 12);
  EXPECT_EQ(count_of("9223372036854775807"), std::numeric_limits<std::int64_t>::max());
}

TEST(ParseCount, RefusesFractionsGarbageAndOverflow) {
  EXPECT_EQ(parse_count("1.2345k").problem, "is not a whole number");
  EXPECT_EQ(parse_count("2.5").problem, "is not a whole number");
  EXPECT_EQ(parse_count("1e-1").problem, "is not a whole number");
  EXPECT_EQ(parse_count("2Mx").problem, "is not a count");
  EXPECT_EQ(parse_count("2 M").problem, "is not a count");
  EXPECT_EQ(parse_count("12abc").problem, "is not a count");
  EXPECT_EQ(parse_count("").problem, "is not a count");
  EXPECT_EQ(parse_count("k").problem, "is not a count");
  EXPECT_EQ(parse_count("2e").problem, "is not a count");
  EXPECT_EQ(parse_count("2m").problem, "is not a count");
  EXPECT_EQ(parse_count("1e19").problem, "is too large");
  EXPECT_EQ(parse_count("9223372036854775808").problem, "is too large");
  EXPECT_EQ(parse_count("1e99999").problem, "is too large");
}

TEST(ParseInteger, AcceptsOnlyPlainWholeNumbers) {
  EXPECT_EQ(parse_integer("8").value, 8);
  EXPECT_EQ(parse_integer("-3").value, -3);
  EXPECT_EQ(parse_integer("+3").value, 3);
  EXPECT_EQ(parse_integer("2.5").problem, "is not an integer");
  EXPECT_EQ(parse_integer("1e3").problem, "is not an integer");
  EXPECT_EQ(parse_integer("8x").problem, "is not an integer");
  EXPECT_EQ(parse_integer(" 8").problem, "is not an integer");
  EXPECT_EQ(parse_integer("").problem, "is not an integer");
  EXPECT_EQ(parse_integer("99999999999999999999").problem, "is too large");
}

TEST(ParseReal, AcceptsDecimalAndExponentForms) {
  EXPECT_DOUBLE_EQ(parse_real("0.2").value, 0.2);
  EXPECT_DOUBLE_EQ(parse_real("-15").value, -15.0);
  EXPECT_DOUBLE_EQ(parse_real("+1.5").value, 1.5);
  EXPECT_DOUBLE_EQ(parse_real("1e-3").value, 1e-3);
  EXPECT_DOUBLE_EQ(parse_real(".5").value, 0.5);
  EXPECT_FALSE(parse_real("inf").ok());
  EXPECT_FALSE(parse_real("nan").ok());
  EXPECT_FALSE(parse_real("0.2m").ok());
  EXPECT_FALSE(parse_real("+-1").ok());
  EXPECT_FALSE(parse_real("").ok());
  EXPECT_EQ(parse_real("1e999").problem, "is too large");
}

TEST(ParseBool, AcceptsTheUsualWordsInAnyCase) {
  for (const char* word : {"true", "TRUE", "yes", "Yes", "on", "1"}) {
    EXPECT_TRUE(parse_bool(word).ok()) << word;
    EXPECT_TRUE(parse_bool(word).value) << word;
  }
  for (const char* word : {"false", "False", "no", "NO", "off", "0"}) {
    EXPECT_TRUE(parse_bool(word).ok()) << word;
    EXPECT_FALSE(parse_bool(word).value) << word;
  }
  EXPECT_EQ(parse_bool("2").problem, "is not a bool");
  EXPECT_EQ(parse_bool("y").problem, "is not a bool");
  EXPECT_EQ(parse_bool("").problem, "is not a bool");
}

TEST(FormatReal, IsShortestAndRoundTrips) {
  EXPECT_EQ(format_real(0.1), "0.1");
  EXPECT_EQ(format_real(400.0), "400");
  EXPECT_EQ(format_real(-0.001), "-0.001");
  for (double x : {0.1, 1.0 / 3.0, 50.8467, 4.3525, -0.01, 1e-300, 1.7976931348623157e308}) {
    EXPECT_EQ(parse_real(format_real(x)).value, x);
  }
}

std::string message_of(const KeySpec& spec, std::string_view text, std::string_view origin) {
  try {
    parse_value(spec, text, origin);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for '" << text << "'";
  return "";
}

TEST(ParseValue, OutOfRangeNamesKeyValueOriginAndAllowed) {
  const KeySpec spec = integer_key("fleet.size", 8, "UAVs", "Fleet size").at_least(1);
  EXPECT_EQ(message_of(spec, "0", "command line"),
            "fleet.size: '0' is out of range (origin: command line); allowed: integer >= 1");
}

TEST(ParseValue, EveryKindOfBadValueSaysWhatIsAllowed) {
  const KeySpec integer = integer_key("a.integer", 1, "", "").in_range(0, 5);
  EXPECT_EQ(message_of(integer, "2.5", "x.ini:3"),
            "a.integer: '2.5' is not an integer (origin: x.ini:3); allowed: integer in [0, 5]");
  EXPECT_EQ(message_of(integer, "9", "x.ini:3"),
            "a.integer: '9' is out of range (origin: x.ini:3); allowed: integer in [0, 5]");
  const KeySpec big = integer_key("a.big", 1, "", "");
  EXPECT_EQ(message_of(big, "3000000000", "o"),
            "a.big: '3000000000' is too large (origin: o); allowed: integer");

  const KeySpec count = count_key("a.count", 1, "", "").at_least(0);
  EXPECT_EQ(message_of(count, "-5", "o"),
            "a.count: '-5' is out of range (origin: o); allowed: count >= 0 "
            "(e.g. 2000000, 2e6, 2M, 500k)");
  EXPECT_NE(message_of(count, "2Mx", "o").find("'2Mx' is not a count"), std::string::npos);

  const KeySpec real = real_key("a.real", 1.0, "m/s", "").above(0);
  EXPECT_EQ(message_of(real, "0", "o"),
            "a.real: '0' is out of range (origin: o); allowed: real > 0");
  EXPECT_EQ(message_of(real, "fast", "o"),
            "a.real: 'fast' is not a real number (origin: o); allowed: real > 0");
  const KeySpec bounded = real_key("a.p", 0.5, "", "").at_least(0).at_most(1);
  EXPECT_EQ(message_of(bounded, "1.5", "o"),
            "a.p: '1.5' is out of range (origin: o); allowed: real in [0, 1]");
  const KeySpec upper = real_key("a.u", 0.5, "", "").above(0).at_most(1);
  EXPECT_EQ(message_of(upper, "2", "o"),
            "a.u: '2' is out of range (origin: o); allowed: real > 0 and <= 1");

  const KeySpec flag = bool_key("a.flag", false, "");
  EXPECT_EQ(message_of(flag, "maybe", "o"),
            "a.flag: 'maybe' is not a bool (origin: o); allowed: true/false, yes/no, on/off, 1/0");

  const KeySpec choice = choice_key("a.mode", "sum", {"sum", "mean"}, "");
  EXPECT_EQ(message_of(choice, "max", "o"),
            "a.mode: 'max' is not one of the choices (origin: o); allowed: one of: sum, mean");
}

TEST(ParseValue, GoodValuesHaveTheirTypes) {
  EXPECT_EQ(std::get<std::int64_t>(parse_value(count_key("a.n", 1, "", ""), "2M", "o")), 2000000);
  EXPECT_EQ(std::get<bool>(parse_value(bool_key("a.b", false, ""), "on", "o")), true);
  EXPECT_EQ(std::get<std::string>(parse_value(string_key("a.s", "", ""), "x y", "o")), "x y");
  EXPECT_EQ(std::get<std::string>(
                parse_value(choice_key("a.c", "sum", {"sum", "mean"}, ""), "mean", "o")),
            "mean");
}

}  // namespace
}  // namespace uavmarl::config
