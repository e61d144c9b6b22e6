#include "hybridcat/core/rng.h"

#include <gtest/gtest.h>

#include <array>

namespace hybridcat {
namespace {

TEST(Rng, SameSeedSameDraws) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniformIndex(7), b.uniformIndex(7));
}

TEST(Rng, UniformIndexStaysInRangeAndCoversIt) {
  Rng rng(1);
  std::array<int, 5> seen{};
  for (int i = 0; i < 5000; ++i) {
    const auto v = rng.uniformIndex(5);
    ASSERT_LT(v, 5u);
    ++seen[v];
  }
  for (int count : seen) EXPECT_GT(count, 800);  // expected 1000 each
}

TEST(Rng, BernoulliExtremesSpendNoDraw) {
  Rng a(9), b(9);
  EXPECT_FALSE(a.bernoulli(0.0));
  EXPECT_TRUE(a.bernoulli(1.0));
  EXPECT_EQ(a, b);
}

TEST(Rng, UniformIsInUnitInterval) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(Rng, DerivedSeedsDiffer) {
  EXPECT_NE(Rng::derive(1, 0), Rng::derive(1, 1));
  EXPECT_NE(Rng::derive(1, 0), Rng::derive(2, 0));
  EXPECT_EQ(Rng::derive(5, 3), Rng::derive(5, 3));
}

}  // namespace
}  // namespace hybridcat
