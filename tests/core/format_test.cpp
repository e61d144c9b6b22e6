#include "hybridcat/core/format.h"

#include <gtest/gtest.h>

#include <limits>

namespace hybridcat {
namespace {

TEST(FormatNumber, WholeNumbersWithoutDecimals) {
  EXPECT_EQ(formatNumber(3.0), "3");
  EXPECT_EQ(formatNumber(100 * 0.58), "58");
  EXPECT_EQ(formatNumber(-0.0001, 2), "0");
  EXPECT_EQ(formatNumber(2.345, 2), "2.35");
  EXPECT_EQ(formatNumber(0.5), "0.5");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "never");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "-");
}

}  // namespace
}  // namespace hybridcat
