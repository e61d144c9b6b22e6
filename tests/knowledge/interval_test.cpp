#include "hybridcat/knowledge/interval.h"

#include <gtest/gtest.h>

#include <vector>

namespace hybridcat::knowledge {
namespace {

// Paper, box under equation 2: [re 0.7; gr 0; ye 0.3; br 0.1] against
// [re 0.6-0.8; gr 0; ye 0; br 0.3-0.4] gives Delta = 0 + 0 + 0.3 + 0.2 = 0.5.
TEST(IntervalDistance, PaperExampleIsHalf) {
  const std::vector<Interval> a{{0.7, 0.7}, {0, 0}, {0.3, 0.3}, {0.1, 0.1}};
  const std::vector<Interval> b{{0.6, 0.8}, {0, 0}, {0, 0}, {0.3, 0.4}};
  EXPECT_NEAR(intervalDistance(a, b), 0.5, 1e-12);
  EXPECT_NEAR(intervalDistance(b, a), 0.5, 1e-12);
}

TEST(Interval, GapIsZeroWhenOverlappingOrTouching) {
  EXPECT_EQ((Interval{0.2, 0.5}.gap({0.4, 0.9})), 0.0);
  EXPECT_EQ((Interval{0.2, 0.5}.gap({0.5, 0.9})), 0.0);
  EXPECT_NEAR((Interval{0.2, 0.3}.gap({0.5, 0.9})), 0.2, 1e-12);
}

TEST(IntervalDistance, OppositeOneHotVectorsAreTwoApart) {
  const std::vector<Interval> red{{1, 1}, {0, 0}};
  const std::vector<Interval> green{{0, 0}, {1, 1}};
  EXPECT_EQ(intervalDistance(red, green), 2.0);
}

TEST(IntervalVector, PointContainsExactlyItsValues) {
  const std::vector<double> values{0.8, 0.2};
  const auto vector = IntervalVector::point(values);
  EXPECT_EQ(vector.count, 1);
  EXPECT_TRUE(vector.contains(values));
  const std::vector<double> other{0.8, 0.21};
  EXPECT_FALSE(vector.contains(other));
  EXPECT_EQ(vector.width(), 0.0);
}

TEST(IntervalVector, AbsorbTakesTheHullAndAddsCounts) {
  auto a = IntervalVector::point(std::vector<double>{0.1, 0.9});
  const auto b = IntervalVector::point(std::vector<double>{0.3, 0.7});
  a.absorb(b);
  EXPECT_EQ(a.count, 2);
  EXPECT_EQ(a.bounds[0], (Interval{0.1, 0.3}));
  EXPECT_EQ(a.bounds[1], (Interval{0.7, 0.9}));
  EXPECT_NEAR(a.width(), 0.4, 1e-12);
}

}  // namespace
}  // namespace hybridcat::knowledge
