// Graded rewards (docs/algorithm.md, D53): with reward_values = estimate an experience keeps the
// mean of its rewards, a category looks past a good action for a better one, and rewards of
// only +1 and -1 run exactly as with reward_values = sign.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner make(RewardValues values) {
  LearnerOptions options = LearnerOptions::defaults();
  options.reward_values = values;
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 5)
      .value();
}

// A supervisor who likes red apples in the toy box and loves them in the fruit basket.
double rateRedApple(ActionId action) {
  if (action == kFruitBasket) return 1.0;
  if (action == kToyBox) return 0.5;
  return -1.0;
}

// One step with a red apple, `first` performed instead of the choice when given.
Decision showRedApple(Learner& learner, std::optional<ActionId> first = std::nullopt) {
  Decision d = learner.perceive(kRedApple).value();
  const Decision chosen = d;
  if (first) d.action = *first;
  EXPECT_TRUE(learner.reward(d, rateRedApple(d.action)).ok());
  return chosen;
}

TEST(Grades, AGoodActionIsLeftForABetterOne) {
  Learner learner = make(RewardValues::Estimate);
  showRedApple(learner, kToyBox);  // good, not the best
  // The category tries what it has not tried, until it finds the best; then it stays there.
  int tries = 0;
  while (showRedApple(learner).action != kFruitBasket) {
    ASSERT_LT(++tries, 3) << "it should have tried each other action at most once";
  }
  for (int i = 0; i < 5; ++i) {
    const Decision d = showRedApple(learner);
    EXPECT_EQ(d.action, kFruitBasket);
    EXPECT_EQ(d.rule, SelectionRule::OwnExperience);
  }
}

TEST(Grades, WithTheSignAloneAGoodActionIsKeptForEver) {
  Learner learner = make(RewardValues::Sign);
  showRedApple(learner, kToyBox);
  for (int i = 0; i < 5; ++i) {
    const Decision d = showRedApple(learner);
    EXPECT_EQ(d.action, kToyBox);
    EXPECT_EQ(d.rule, SelectionRule::OwnExperience);
  }
  const Category& category = *learner.findCategory(learner.categoryIds().front());
  EXPECT_EQ(category.rewarded[kToyBox], 0u) << "the sign reading counts nothing";
}

TEST(Grades, TheEstimateIsTheMeanOfTheRewardsSinceTheSignWasSet) {
  Learner learner = make(RewardValues::Estimate);
  for (double value : {1.0, 0.6, 0.8}) {
    Decision d = learner.perceive(kRedApple).value();
    d.action = kFruitBasket;
    ASSERT_TRUE(learner.reward(d, value).ok());
  }
  const Category& category = *learner.findCategory(learner.categoryIds().front());
  EXPECT_EQ(category.experiences[kFruitBasket], Experience::Positive);
  EXPECT_DOUBLE_EQ(category.estimate(kFruitBasket), 0.8);
  EXPECT_EQ(category.rewarded[kFruitBasket], 3u);
  // A neutral reward says nothing about how good the kept experience is.
  Decision d = learner.perceive(kRedApple).value();
  d.action = kFruitBasket;
  ASSERT_TRUE(learner.reward(d, 0.0).ok());
  EXPECT_DOUBLE_EQ(learner.findCategory(category.id)->estimate(kFruitBasket), 0.8);
  EXPECT_EQ(learner.findCategory(category.id)->rewarded[kFruitBasket], 3u);
}

TEST(Grades, RewardsOfOnlyPlusAndMinusOneRunAsTheSignDoes) {
  Learner graded = make(RewardValues::Estimate);
  Learner signs = make(RewardValues::Sign);
  const std::vector<SortingObject> kinds{kRedApple, kGreenApple, kBrownApple,
                                         kRedBlock, kGreenBlock, kYellowBlock};
  const std::vector<ActionId> truth{kFruitBasket, kFruitBasket, kRubbishBin,
                                    kToyBox,      kToyBox,      kToyBox};
  Rng rng(11);
  for (int step = 0; step < 300; ++step) {
    const std::size_t k = rng.uniformIndex(kinds.size());
    const Decision a = graded.perceive(kinds[k]).value();
    const Decision b = signs.perceive(kinds[k]).value();
    ASSERT_EQ(a, b) << "step " << step + 1;
    const Reward reward = a.action == truth[k] ? Reward::Positive : Reward::Negative;
    ASSERT_EQ(graded.reward(a, reward).value(), signs.reward(b, reward).value());
  }
  // The same knowledge, but for the counts that only the estimates keep.
  LearnerState counted = graded.state();
  LearnerState plain = signs.state();
  for (Category& c : counted.categories) {
    for (std::size_t a = 0; a < c.rewarded.size(); ++a) {
      if (c.rewarded[a] > 0) {
        EXPECT_EQ(std::abs(c.estimates[a]), 1.0);
      }
    }
    std::fill(c.estimates.begin(), c.estimates.end(), 0.0);
    std::fill(c.rewarded.begin(), c.rewarded.end(), 0u);
  }
  counted.options.reward_values = RewardValues::Sign;
  EXPECT_EQ(counted, plain);
}

TEST(Grades, ARewardOutsideMinusOneToOneIsRefusedAndChangesNothing) {
  Learner learner = make(RewardValues::Estimate);
  showRedApple(learner, kFruitBasket);
  const Decision d = learner.perceive(kRedApple).value();
  const LearnerState before = learner.state();
  for (double bad : {1.5, -1.01, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    const auto refused = learner.reward(d, bad);
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.error().message.find("not a number in [-1, 1]"), std::string::npos)
        << refused.error().message;
  }
  EXPECT_EQ(learner.state(), before);
  EXPECT_TRUE(learner.reward(d, 0.7).ok()) << "the decision still awaits its reward";
}

TEST(Grades, AStateWhoseEstimateDisagreesWithItsExperienceIsRefused) {
  Learner learner = make(RewardValues::Estimate);
  showRedApple(learner, kFruitBasket);
  LearnerState state = learner.state();
  ASSERT_EQ(state.categories.front().rewarded[kFruitBasket], 1u);
  state.categories.front().estimates[kFruitBasket] = -0.5;
  const auto refused = Learner::fromState(state);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("another sign"), std::string::npos)
      << refused.error().message;
  state.categories.front().estimates[kFruitBasket] = 1.5;
  EXPECT_FALSE(Learner::fromState(state).ok());
}

TEST(Grades, WordsAndNumbersAreReadAsRewards) {
  EXPECT_EQ(parseRewardValue("+").value(), 1.0);
  EXPECT_EQ(parseRewardValue("bad").value(), -1.0);
  EXPECT_EQ(parseRewardValue("neutral").value(), 0.0);
  EXPECT_EQ(parseRewardValue("0.5").value(), 0.5);
  EXPECT_EQ(parseRewardValue("+0.25").value(), 0.25);
  EXPECT_EQ(parseRewardValue("-0.75").value(), -0.75);
  const auto outside = parseRewardValue("1.5");
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("'1.5' is outside [-1, 1]"), std::string::npos);
  const auto word = parseRewardValue("great");
  ASSERT_FALSE(word.ok());
  EXPECT_NE(word.error().message.find("unknown reward 'great'"), std::string::npos);
  EXPECT_FALSE(parseRewardValue("").ok());
  EXPECT_FALSE(parseRewardValue("0.5x").ok());
  EXPECT_EQ(formatRewardValue(1.0), "positive");
  EXPECT_EQ(formatRewardValue(0.0), "neutral");
  EXPECT_EQ(formatRewardValue(0.25), "0.25");
  EXPECT_EQ(parseRewardValue(formatRewardValue(-0.3)).value(), -0.3);
}

}  // namespace
}  // namespace hybridcat::knowledge
