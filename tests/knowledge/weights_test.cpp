#include "hybridcat/knowledge/weights.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace hybridcat::knowledge {
namespace {

double sum(const Weights& w) { return std::accumulate(w.values().begin(), w.values().end(), 0.0); }

TEST(Weights, StartAtOneWithExperienceLast) {
  const Weights weights(2);
  ASSERT_EQ(weights.size(), 3u);
  EXPECT_EQ(weights.experienceIndex(), 2u);
  for (double w : weights.values()) EXPECT_EQ(w, 1.0);
  EXPECT_EQ(weights.total(), 3.0);
}

TEST(Weights, DecreaseSpreadsEquallyOverTheOthers) {
  Weights weights(2);
  EXPECT_DOUBLE_EQ(weights.decrease(0, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(weights[0], 0.9);
  EXPECT_DOUBLE_EQ(weights[1], 1.05);
  EXPECT_DOUBLE_EQ(weights[2], 1.05);
  EXPECT_NEAR(sum(weights), 3.0, 1e-12);
}

TEST(Weights, NeverBelowZero) {
  Weights weights(2);
  EXPECT_DOUBLE_EQ(weights.decrease(1, 0.7), 0.7);
  EXPECT_DOUBLE_EQ(weights.decrease(1, 0.7), 0.3);
  EXPECT_EQ(weights[1], 0.0);
  EXPECT_EQ(weights.decrease(1, 0.7), 0.0);
  EXPECT_NEAR(sum(weights), 3.0, 1e-12);
}

TEST(Weights, DecreaseAmongFeaturesLeavesTheExperienceWeight) {
  Weights weights(3);
  EXPECT_DOUBLE_EQ(weights.decreaseAmongFeatures(0, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(weights[0], 0.8);
  EXPECT_DOUBLE_EQ(weights[1], 1.1);
  EXPECT_DOUBLE_EQ(weights[2], 1.1);
  EXPECT_EQ(weights[3], 1.0);
  EXPECT_DOUBLE_EQ(weights.decreaseAmongFeatures(0, 1.0), 0.8);  // only what is left
  EXPECT_EQ(weights[0], 0.0);
  EXPECT_EQ(weights[3], 1.0);
  EXPECT_NEAR(sum(weights), 4.0, 1e-12);
}

TEST(Weights, EqualizeFeaturesKeepsTheirSumAndTheExperienceWeight) {
  Weights weights(3);
  weights.decrease(3, 0.6);  // experience 0.4, features 1.2 each
  weights.decreaseAmongFeatures(1, 0.9);
  EXPECT_TRUE(weights.equalizeFeatures());
  for (std::size_t f = 0; f < 3; ++f) EXPECT_NEAR(weights[f], 1.2, 1e-12);
  EXPECT_NEAR(weights[3], 0.4, 1e-12);
  EXPECT_FALSE(weights.equalizeFeatures());
}

TEST(Weights, ShareFeaturesKeepsTheirSumAndTheExperienceWeight) {
  Weights weights(2);
  weights.decrease(2, 0.5);  // experience 0.5, features 1.25 each
  const std::vector<double> shares{3.0, 1.0};
  EXPECT_TRUE(weights.shareFeatures(shares));
  EXPECT_NEAR(weights[0], 1.875, 1e-12);
  EXPECT_NEAR(weights[1], 0.625, 1e-12);
  EXPECT_NEAR(weights[2], 0.5, 1e-12);
  EXPECT_FALSE(weights.shareFeatures(shares));  // already shared so
  const std::vector<double> none{0.0, 0.0};
  EXPECT_FALSE(weights.shareFeatures(none));  // no belief at all: nothing to share by
  EXPECT_NEAR(weights[0], 1.875, 1e-12);
}

// A share that differs only by rounding is not written: the weights are exactly as before,
// since a change that reports no change would let similarities move unchecked.
TEST(Weights, ShareFeaturesWithinRoundingLeavesTheWeightsExactly) {
  Weights weights(2);
  const std::vector<double> almost_all{1.0, 1e-15};
  EXPECT_TRUE(weights.shareFeatures(almost_all));
  const std::vector<double> before(weights.values().begin(), weights.values().end());
  const std::vector<double> all{1.0, 1e-17};
  EXPECT_FALSE(weights.shareFeatures(all));
  EXPECT_EQ(std::vector<double>(weights.values().begin(), weights.values().end()), before);
}

TEST(Weights, AssignChecksTheInvariant) {
  Weights weights(1);
  EXPECT_TRUE(weights.assign(std::vector<double>{0.5, 1.5}));
  EXPECT_FALSE(weights.assign(std::vector<double>{-0.5, 2.5}));
  EXPECT_FALSE(weights.assign(std::vector<double>{1.0, 1.5}));
  EXPECT_FALSE(weights.assign(std::vector<double>{2.0}));
  EXPECT_DOUBLE_EQ(weights[0], 0.5);
}

}  // namespace
}  // namespace hybridcat::knowledge
