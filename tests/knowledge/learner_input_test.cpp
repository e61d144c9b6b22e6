// Bad input is rejected with an error that names it, and leaves the learner unchanged.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "learner_state.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner trainedLearner() {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 3)
                        .value();
  for (const auto& object : {kRedApple, kRedBlock, kGreenApple}) {
    const Decision d = learner.perceive(object).value();
    EXPECT_TRUE(learner.reward(d, Reward::Negative).ok());
  }
  return learner;
}

TEST(LearnerInput, RejectsBadOptions) {
  LearnerOptions options;
  options.theta_mf = 3.0;
  auto learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 1);
  ASSERT_FALSE(learner.ok());
  EXPECT_EQ(learner.error().code, ErrorCode::InvalidArgument);
  EXPECT_NE(learner.error().message.find("theta_mf"), std::string::npos);
}

TEST(LearnerInput, RejectsMalformedObjectsWithoutChange) {
  Learner learner = trainedLearner();
  const LearnerSnapshot before = snapshot(learner);
  const std::vector<std::vector<double>> bad = {
      {1, 0, 0, 0, 1},                                            // too short
      {1, 0, 0, 0, 1, 0, 0},                                      // too long
      {1, 0, std::numeric_limits<double>::quiet_NaN(), 0, 1, 0},  // NaN
      {1, 0, 0, 0, 1, -0.1},                                      // out of range
      {1, 0, 0, 0, std::numeric_limits<double>::infinity(), 0}    // infinite
  };
  for (const auto& object : bad) {
    auto decision = learner.perceive(object);
    ASSERT_FALSE(decision.ok());
    EXPECT_EQ(decision.error().code, ErrorCode::InvalidInput);
    EXPECT_FALSE(decision.error().message.empty());
  }
  EXPECT_EQ(snapshot(learner), before);
}

TEST(LearnerInput, RejectsUnknownActionWithoutChange) {
  Learner learner = trainedLearner();
  Decision decision = learner.perceive(kBrownApple).value();
  const LearnerSnapshot before = snapshot(learner);
  decision.action = 3;
  auto summary = learner.reward(decision, Reward::Positive);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("action index 3"), std::string::npos);
  EXPECT_EQ(snapshot(learner), before);
  // The decision is still pending and can be rewarded correctly afterwards.
  decision.action = kRubbishBin;
  EXPECT_TRUE(learner.reward(decision, Reward::Positive).ok());
}

TEST(LearnerInput, RejectsStaleAndRepeatedRewards) {
  Learner learner = trainedLearner();
  const Decision old = learner.perceive(kBrownApple).value();
  const Decision latest = learner.perceive(kYellowBlock).value();
  const LearnerSnapshot before = snapshot(learner);
  auto stale = learner.reward(old, Reward::Positive);
  ASSERT_FALSE(stale.ok());
  EXPECT_NE(stale.error().message.find("stale"), std::string::npos);
  EXPECT_EQ(snapshot(learner), before);

  ASSERT_TRUE(learner.reward(latest, Reward::Positive).ok());
  auto twice = learner.reward(latest, Reward::Positive);
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("no decision"), std::string::npos);
}

TEST(LearnerInput, RejectsRewardBeforeAnyPerception) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 3)
                        .value();
  EXPECT_FALSE(learner.reward(Decision{}, Reward::Positive).ok());
  EXPECT_EQ(learner.categoryCount(), 0u);
}

TEST(LearnerInput, UnknownCategoryIdThrowsOnSimilarity) {
  Learner learner = trainedLearner();
  EXPECT_THROW((void)learner.similarity(1, 999), std::out_of_range);
  EXPECT_EQ(learner.findCategory(999), nullptr);
}

}  // namespace
}  // namespace hybridcat::knowledge
