#include "hybridcat/eval/statistics.h"

#include <gtest/gtest.h>

#include <limits>

namespace hybridcat::eval {
namespace {

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> values{5, 1, 3, 2, 4};
  EXPECT_DOUBLE_EQ(quantile(values, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(values, 0.1), 1.4);
  EXPECT_DOUBLE_EQ(quantile(values, 0.9), 4.6);
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
}

TEST(Quantile, InfiniteValuesSortLast) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values{1, 2, inf, inf};
  EXPECT_DOUBLE_EQ(quantile(values, 0.1), 1.3);
  EXPECT_EQ(quantile(values, 0.5), inf);
  const auto p = percentiles(values);
  EXPECT_EQ(p.count, 4u);
  EXPECT_EQ(p.p90, inf);
}

}  // namespace
}  // namespace hybridcat::eval
