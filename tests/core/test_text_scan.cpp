#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>

#include "headway/io/text_scan.hpp"

using namespace headway;

TEST(TextScan, LinesWithCrLfAndUnterminatedLast) {
  LineCursor c("a\r\nb\nc");
  std::string_view l;
  ASSERT_TRUE(c.next(l));
  EXPECT_EQ(l, "a");
  EXPECT_FALSE(c.last_line_unterminated());
  ASSERT_TRUE(c.next(l));
  EXPECT_EQ(l, "b");
  ASSERT_TRUE(c.next(l));
  EXPECT_EQ(l, "c");
  EXPECT_TRUE(c.last_line_unterminated());
  EXPECT_EQ(c.line_number(), 3u);
  EXPECT_FALSE(c.next(l));
}

TEST(TextScan, FieldsKeepEmptyOnes) {
  FieldCursor f("1;;3", ';');
  std::string_view v;
  ASSERT_TRUE(f.next(v));
  EXPECT_EQ(v, "1");
  ASSERT_TRUE(f.next(v));
  EXPECT_EQ(v, "");
  ASSERT_TRUE(f.next(v));
  EXPECT_EQ(v, "3");
  EXPECT_FALSE(f.next(v));
}

TEST(TextScan, Numbers) {
  double v = 0;
  EXPECT_EQ(parse_number("1.5E-1", v), NumberStatus::ok);
  EXPECT_DOUBLE_EQ(v, 0.15);
  EXPECT_EQ(parse_number(" +2 ", v), NumberStatus::ok);
  EXPECT_DOUBLE_EQ(v, 2.0);
  EXPECT_EQ(parse_number("\"-3.25\"", v), NumberStatus::ok);
  EXPECT_DOUBLE_EQ(v, -3.25);
  EXPECT_EQ(parse_number("1,5", v, true), NumberStatus::ok);
  EXPECT_DOUBLE_EQ(v, 1.5);
  EXPECT_EQ(parse_number("1,5", v, false), NumberStatus::invalid);
  EXPECT_EQ(parse_number("abc", v), NumberStatus::invalid);
  EXPECT_EQ(parse_number("", v), NumberStatus::empty);
  EXPECT_EQ(parse_number("NaN", v), NumberStatus::not_finite);
  EXPECT_EQ(parse_number("inf", v), NumberStatus::not_finite);
  EXPECT_EQ(parse_number("-Infinity", v), NumberStatus::not_finite);
  EXPECT_EQ(parse_number("1e999", v), NumberStatus::not_finite);
}

TEST(TextScan, FastPathAgreesWithFromCharsBitForBit) {
  const char* samples[] = {"0.0291", "82183.7920", "-21.48000", "-0.80695", "9.8100000000001", "0.00123",
                           "123456789012345", "-130.844269", "1.958608333E-2", "49.461282667648", "11.111404024309",
                           "0", "-0", "5.", ".5", "1574567416839", "0.25280505", "3.14159265358979323846"};
  for (const char* s : samples) {
    double fast = 0, slow = 0;
    ASSERT_EQ(parse_number(s, fast), NumberStatus::ok) << s;
    const std::string str(s);
    std::from_chars(str.data(), str.data() + str.size(), slow);
    EXPECT_EQ(fast, slow) << s;
  }
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100000; ++k) {
    char buf[40];
    const int decimals = static_cast<int>(rng() % 10);
    const double v = (static_cast<double>(rng() % 2000000000) - 1e9) / 1e4;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    double fast = 0, slow = 0;
    ASSERT_EQ(parse_number(buf, fast), NumberStatus::ok) << buf;
    std::from_chars(buf, buf + std::strlen(buf), slow);
    ASSERT_EQ(fast, slow) << buf;
  }
}
