#include <gtest/gtest.h>

#include "headway/text_scan.hpp"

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
