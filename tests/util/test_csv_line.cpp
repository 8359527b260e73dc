#include <gtest/gtest.h>

#include "ompl_deform/util/CsvLine.h"

using ompl_deform::util::CsvLine;

TEST(CsvLine, TrimsBlanksOnBothSides) {
  EXPECT_EQ(CsvLine::trim(" \t a b \r"), "a b");
  EXPECT_EQ(CsvLine::trim(" \t\r"), "");
  EXPECT_EQ(CsvLine::trim("x"), "x");
}

TEST(CsvLine, SplitsOnEveryCommaAndTrimsFields) {
  EXPECT_EQ(CsvLine::split("a, b ,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(CsvLine::split("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
  EXPECT_EQ(CsvLine::split(""), (std::vector<std::string>{""}));
  EXPECT_EQ(CsvLine::split(",").size(), 2u);
}
