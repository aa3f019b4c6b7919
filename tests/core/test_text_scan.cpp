// SPDX-License-Identifier: GPL-3.0-or-later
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

TEST(TextScan, SimpleNumberFieldsInOnePassAgreeWithParseNumber) {
  // Every field either reads in the one-pass scan with parse_number's value, or leaves the
  // cursor in place for next() and parse_number (blanks, quotes, exponents, long mantissas, text).
  const std::string line = "0.0291;-82183.7920;+3;;1.5E-1; 2 ;\"4\";1234567890123456;abc;007.50;-;.5;5.";
  FieldCursor fast(line, ';'), plain(line, ';');
  std::string_view field;
  int simple = 0;
  for (;;) {
    double v = 0.0;
    const FieldCursor::Simple s = fast.next_simple_number(v);
    const bool more = plain.next(field);
    if (s == FieldCursor::Simple::no_field) {
      EXPECT_FALSE(more);
      break;
    }
    ASSERT_TRUE(more);
    double expected = 0.0;
    if (s == FieldCursor::Simple::ok) {
      ++simple;
      ASSERT_EQ(parse_number(field, expected), NumberStatus::ok) << field;
      EXPECT_EQ(std::memcmp(&v, &expected, sizeof v), 0) << field;
    } else {
      std::string_view again;
      ASSERT_TRUE(fast.next(again));
      EXPECT_EQ(again, field);
    }
  }
  EXPECT_EQ(simple, 6);  // 0.0291, -82183.7920, +3, 007.50, .5 and 5.
}

TEST(TextScan, LineCursorReportsProgressEveryFewBytes) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "line of twenty chars\n";  // 21 bytes a line
  std::vector<std::size_t> done;
  LineCursor c(text, [&](std::size_t d, std::size_t total) {
    EXPECT_EQ(total, text.size());
    done.push_back(d);
  }, 1000);
  std::string_view l;
  std::size_t lines = 0;
  while (c.next(l)) ++lines;
  EXPECT_EQ(lines, 1000u);
  ASSERT_EQ(done.size(), 20u);  // 21,000 bytes, a report once 1,000 more are behind the cursor
  for (std::size_t i = 0; i < done.size(); ++i) {
    EXPECT_EQ(done[i] % 21, 0u);  // at a line's start
    if (i > 0) {
      EXPECT_GE(done[i], done[i - 1] + 1000);
    }
  }
}

TEST(TextScan, ProgressMayStopTheReader) {
  const std::string text(100000, '\n');
  LineCursor c(text, [](std::size_t d, std::size_t) { if (d > 50000) throw std::runtime_error("stop"); }, 4096);
  std::string_view l;
  EXPECT_THROW(while (c.next(l)) {}, std::runtime_error);
  EXPECT_LT(c.line_number(), 60000u);
}
