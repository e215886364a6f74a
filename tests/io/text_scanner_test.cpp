// Line/token scanning and from_chars number parsing used by every text mesh reader.
#include "ricciquad/io/text_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rq {
namespace {

std::vector<std::string> all_lines(std::string_view text, bool strip_comments) {
  LineScanner lines(text, strip_comments);
  std::vector<std::string> out;
  std::string_view line;
  while (lines.next(line)) out.emplace_back(line);
  return out;
}

TEST(LineScanner, SplitsLfAndCrlfAndNumbersLines) {
  LineScanner lines("a\r\nb\n\nc", false);
  std::string_view line;
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "a");
  EXPECT_EQ(lines.line_number(), 1);
  EXPECT_EQ(lines.offset(), 3u);
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "b");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "c");
  EXPECT_EQ(lines.line_number(), 4);
  EXPECT_FALSE(lines.next(line));
}

TEST(LineScanner, SkipsAUtf8ByteOrderMark) {
  EXPECT_EQ(all_lines("\xEF\xBB\xBFv 1 2 3\n", false), (std::vector<std::string>{"v 1 2 3"}));
}

TEST(LineScanner, StripsCommentsOnlyWhenAsked) {
  EXPECT_EQ(all_lines("v 1 # note\n# all\n", true), (std::vector<std::string>{"v 1 ", ""}));
  EXPECT_EQ(all_lines("comment # kept\n", false), (std::vector<std::string>{"comment # kept"}));
}

TEST(TokenScanner, SplitsOnSpacesAndTabs) {
  TokenScanner tokens(" \tf 1/2/3\t 4//5  ");
  std::string_view token;
  std::vector<std::string> got;
  while (tokens.next(token)) got.emplace_back(token);
  EXPECT_EQ(got, (std::vector<std::string>{"f", "1/2/3", "4//5"}));
}

TEST(ParseDouble, AcceptsDecimalExponentSignAndNonFinite) {
  double x = 0;
  ASSERT_TRUE(parse_double("+1.5", x));
  EXPECT_EQ(x, 1.5);
  ASSERT_TRUE(parse_double("-2e-3", x));
  EXPECT_EQ(x, -2e-3);
  ASSERT_TRUE(parse_double(".25", x));
  EXPECT_EQ(x, 0.25);
  ASSERT_TRUE(parse_double("0.1", x));
  EXPECT_EQ(x, 0.1);
  ASSERT_TRUE(parse_double("nan", x));
  EXPECT_TRUE(std::isnan(x));
  ASSERT_TRUE(parse_double("-inf", x));
  EXPECT_TRUE(std::isinf(x) && x < 0);
  ASSERT_TRUE(parse_double("1e999", x));  // beyond double range: infinity, like strtod
  EXPECT_TRUE(std::isinf(x) && x > 0);
  ASSERT_TRUE(parse_double("1e-400", x));  // underflows to zero
  EXPECT_EQ(x, 0.0);
}

TEST(ParseDouble, RejectsMalformedNumbers) {
  double x = 0;
  for (const char* bad : {"", "+", "-", "abc", "1.2.3", "1,5", "1e", "+-1", "0x1p3", "1.0f", "--1"})
    EXPECT_FALSE(parse_double(bad, x)) << bad;
}

TEST(ParseInteger, AcceptsSignedDecimalsAndRejectsTheRest) {
  long long i = 0;
  ASSERT_TRUE(parse_integer("-12", i));
  EXPECT_EQ(i, -12);
  ASSERT_TRUE(parse_integer("+7", i));
  EXPECT_EQ(i, 7);
  for (const char* bad : {"", "1.0", "1e3", "x", "+-1", "99999999999999999999"})
    EXPECT_FALSE(parse_integer(bad, i)) << bad;
}

TEST(ErrorAtLine, NamesFileAndLine) {
  EXPECT_STREQ(error_at_line("bunny.off", 12, "expected 3 coordinates, found 2").what(),
               "bunny.off line 12: expected 3 coordinates, found 2");
}

TEST(QuotedToken, ShortensLongTokens) {
  EXPECT_EQ(quoted_token("abc"), "'abc'");
  EXPECT_EQ(quoted_token(std::string(100, 'x')), "'" + std::string(40, 'x') + "...'");
  EXPECT_EQ(quoted_token("\x1b[31mBAD\x07"), "'\\x1b[31mBAD\\x07'");
  EXPECT_EQ(quoted_token("caf\xc3\xa9"), "'caf\\xc3\\xa9'");
}

}  // namespace
}  // namespace rq
