#include "hybridcat/eval/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hybridcat/core/rng.h"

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

TEST(MeanInterval, SpansTwoStandardErrorsAroundTheMean) {
  // Mean 2, sample standard deviation sqrt(2.5), so 1.96 * sqrt(2.5 / 5) either side.
  const auto interval = meanInterval({0, 1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(interval.mean, 2.0);
  EXPECT_NEAR(interval.high - interval.mean, 1.96 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(interval.mean - interval.low, 1.96 * std::sqrt(0.5), 1e-12);
  EXPECT_EQ(interval.count, 5u);
  const auto one = meanInterval({7});
  EXPECT_EQ(one.low, 7.0);
  EXPECT_EQ(one.high, 7.0);
  EXPECT_EQ(meanInterval({}).count, 0u);
}

TEST(ValueCounts, GivesExactlyTheQuantilesOfTheSampleWrittenOut) {
  const double inf = std::numeric_limits<double>::infinity();
  Rng rng(5);
  for (std::size_t size : {1UL, 2UL, 3UL, 10UL, 57UL, 1000UL}) {
    std::vector<double> sample;
    ValueCounts counts;
    for (std::size_t i = 0; i < size; ++i) {
      // Few distinct values, some of them infinite: what run measures look like.
      const double value = rng.bernoulli(0.1) ? inf : static_cast<double>(rng.uniformIndex(12));
      sample.push_back(value);
      counts.add(value);
    }
    EXPECT_EQ(counts.count(), size);
    for (double q : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0}) {
      EXPECT_EQ(counts.quantile(q), quantile(sample, q)) << size << " values, q " << q;
    }
    EXPECT_EQ(counts.percentiles(), percentiles(sample));
  }
  EXPECT_EQ(ValueCounts{}.quantile(0.5), 0.0);
}

}  // namespace
}  // namespace hybridcat::eval
