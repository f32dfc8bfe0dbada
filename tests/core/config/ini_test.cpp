#include "core/config/ini.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace uavmarl::config {
namespace {

std::string parse_error(std::string_view text) {
  try {
    parse_ini(text, "x.ini");
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(ParseIni, ReadsSectionsCommentsAndWhitespace) {
  const auto entries = parse_ini(
      "# a comment\n"
      "; another comment\n"
      "\n"
      "run.seed = 3\n"
      "[fleet]\n"
      "  size   =   12   # inline comment\n"
      "[ tasks ]  ; comment after a header\n"
      "arrival_rate=0.3;not a comment\n"
      "p_critical = 0.1 ; comment\n"
      "\t  # indented comment\n"
      "[run]\n"
      "out = results/a#b.h5\n"
      "experiment =\n",
      "x.ini");
  ASSERT_EQ(entries.size(), 6u);
  EXPECT_EQ(entries[0].key, "run.seed");
  EXPECT_EQ(entries[0].value, "3");
  EXPECT_EQ(entries[0].line, 4);
  EXPECT_EQ(entries[1].key, "fleet.size");
  EXPECT_EQ(entries[1].value, "12");
  EXPECT_EQ(entries[1].line, 6);
  EXPECT_EQ(entries[2].key, "tasks.arrival_rate");
  EXPECT_EQ(entries[2].value, "0.3;not a comment");
  EXPECT_EQ(entries[3].value, "0.1");
  EXPECT_EQ(entries[4].value, "results/a#b.h5");
  EXPECT_EQ(entries[5].key, "run.experiment");
  EXPECT_EQ(entries[5].value, "");
}

TEST(ParseIni, AcceptsCrlfByteOrderMarkAndQuotedValues) {
  const auto entries = parse_ini(
      "\xEF\xBB\xBF[run]\r\n"
      "out = \"  a # b ; c \\\"q\\\" \\\\ \\n\"  # comment\r\n"
      "experiment = caf\xC3\xA9\r\n",
      "x.ini");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].value, "  a # b ; c \"q\" \\ \n");
  EXPECT_EQ(entries[1].value, "caf\xC3\xA9");
}

TEST(ParseIni, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(parse_error("[fleet]\nsize 8\n"),
            "x.ini:2: expected 'key = value', '[section]' or a comment, got 'size 8'");
  EXPECT_EQ(parse_error("[fleet\nsize = 8\n"), "x.ini:1: a section header has no closing ']'");
  EXPECT_EQ(parse_error("[]\n"), "x.ini:1: bad section name '[]'");
  EXPECT_EQ(parse_error("[fleet] size = 8\n"), "x.ini:1: text after the section header");
  EXPECT_EQ(parse_error("[fleet]\n= 8\n"), "x.ini:2: bad key ''");
  EXPECT_EQ(parse_error("[fleet]\nfleet size = 8\n"), "x.ini:2: bad key 'fleet size'");
  EXPECT_EQ(parse_error("[run]\nout = \"abc\n"), "x.ini:2: a quoted value has no closing quote");
  EXPECT_EQ(parse_error("[run]\nout = \"abc\" def\n"), "x.ini:2: text after the closing quote");
  EXPECT_EQ(parse_error("[run]\nout = \"a\\qb\"\n"),
            "x.ini:2: unknown escape '\\q' in a quoted value");
}

TEST(ParseIni, KeysOutsideSectionsNeedTheirFullName) {
  EXPECT_EQ(parse_error("\n\nsize = 8\n"),
            "x.ini:3: key 'size' is outside any [section]; put it under a [section] header or "
            "write its full name (section.key)");
}

TEST(ParseIni, AKeyGivenTwiceInOneFileIsAnError) {
  EXPECT_EQ(parse_error("[fleet]\nsize = 8\n[tasks]\n[fleet]\nsize = 4\n"),
            "x.ini:5: fleet.size is set twice (first at line 2)");
  EXPECT_EQ(parse_error("fleet.size = 8\n[fleet]\nsize = 4\n"),
            "x.ini:3: fleet.size is set twice (first at line 1)");
}

TEST(ParseIni, BinaryTextIsRefusedWithItsLine) {
  EXPECT_EQ(parse_error(std::string("[fleet]\nsize = 8\x00\n", 17)),
            "x.ini:2: not a text file (NUL byte)");
  EXPECT_EQ(parse_error("[fleet]\n\nsize = \xFF\xFE\n"),
            "x.ini:3: not a text file (invalid UTF-8)");
  EXPECT_EQ(parse_error("a.b = \xC0\xAF\n"), "x.ini:1: not a text file (invalid UTF-8)");
  EXPECT_EQ(parse_error("a.b = \xED\xA0\x80\n"), "x.ini:1: not a text file (invalid UTF-8)");
  EXPECT_EQ(parse_error("a.b = \xE2\x82\n"), "x.ini:1: not a text file (invalid UTF-8)");
  EXPECT_NO_THROW(parse_ini("a.b = \xF0\x9F\x9A\x81 \xE2\x82\xAC\n", "x.ini"));
}

TEST(QuoteIniValue, QuotesOnlyWhenNeededAndReadsBack) {
  EXPECT_EQ(quote_ini_value("results/x.h5"), "results/x.h5");
  EXPECT_EQ(quote_ini_value(""), "");
  EXPECT_EQ(quote_ini_value("a#b"), "\"a#b\"");
  EXPECT_EQ(quote_ini_value(" lead"), "\" lead\"");
  for (std::string value :
       {"a # b", "x;y", " both ", "\"quoted\"", "back\\slash # x", "line\nbreak", "tab\there #"}) {
    const auto entries = parse_ini("[s]\nk = " + quote_ini_value(value) + "\n", "x.ini");
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].value, value);
  }
}

}  // namespace
}  // namespace uavmarl::config
