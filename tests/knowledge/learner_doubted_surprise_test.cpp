// doubted_surprise (docs/algorithm.md, D62): once the supervisor has been seen to lapse, a
// reward held as a possible lapse says nothing to the change detector until the next reward of
// its category and action upholds it.

#include <gtest/gtest.h>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

void act(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  ASSERT_TRUE(learner.reward(d, reward).ok());
}

// Red apples to the basket, yellow and green blocks (one category) to the toy box, brown
// apples to the bin, each confirmed after the reward that taught it; with `lapse`, one negative
// reward of a red apple that the next one shows to be a lapse.
Learner taught(DoubtedSurprise doubted, bool lapse) {
  LearnerOptions options = LearnerOptions::defaults();
  options.doubted_surprise = doubted;
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 3).value();
  for (int i = 0; i < 4; ++i) {
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kYellowBlock, kToyBox, Reward::Positive);
    act(learner, kGreenBlock, kToyBox, Reward::Positive);
    act(learner, kBrownApple, kRubbishBin, Reward::Positive);
  }
  if (lapse) {
    act(learner, kRedApple, kFruitBasket, Reward::Negative);
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
  }
  return learner;
}

TEST(DoubtedSurprise, OnceALapseWasSeenADoubtedRewardSaysNothingUntilUpheld) {
  Learner withheld = taught(DoubtedSurprise::Withheld, true);
  Learner counts = taught(DoubtedSurprise::Counts, true);
  ASSERT_EQ(withheld.state().lapses_seen, 1u);
  const double before = withheld.state().change_evidence;
  ASSERT_EQ(counts.state().change_evidence, before);
  for (Learner* learner : {&withheld, &counts}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
  }
  EXPECT_EQ(withheld.state().change_evidence, before);
  EXPECT_GT(counts.state().change_evidence, before);

  // The next reward of the blocks' toy box contradicts as well: the doubt is upheld, and that
  // reward is heard.
  act(withheld, kYellowBlock, kToyBox, Reward::Negative);
  EXPECT_GT(withheld.state().change_evidence, before);
}

TEST(DoubtedSurprise, LapsesInARowOfSeveralCategoriesAreNoWorldChange) {
  Learner withheld = taught(DoubtedSurprise::Withheld, true);
  Learner counts = taught(DoubtedSurprise::Counts, true);
  for (Learner* learner : {&withheld, &counts}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
    act(*learner, kRedApple, kFruitBasket, Reward::Negative);
    act(*learner, kBrownApple, kRubbishBin, Reward::Negative);
  }
  EXPECT_EQ(counts.worldChanges(), 1u);
  EXPECT_EQ(withheld.worldChanges(), 0u);
  // All three were lapses: the next rewards agree with what the categories knew, and every
  // experience stands.
  act(withheld, kYellowBlock, kToyBox, Reward::Positive);
  act(withheld, kRedApple, kFruitBasket, Reward::Positive);
  act(withheld, kBrownApple, kRubbishBin, Reward::Positive);
  EXPECT_EQ(withheld.state().lapses_seen, 4u);
  EXPECT_EQ(withheld.worldChanges(), 0u);
  for (const auto& [object, action] :
       {std::pair{kGreenBlock, kToyBox}, std::pair{kRedApple, kFruitBasket},
        std::pair{kBrownApple, kRubbishBin}}) {
    Learner probe = withheld;
    EXPECT_EQ(probe.perceive(object).value().action, action);
  }
}

TEST(DoubtedSurprise, BeforeAnyLapseADoubtedRewardIsHeardAtOnce) {
  Learner withheld = taught(DoubtedSurprise::Withheld, false);
  Learner counts = taught(DoubtedSurprise::Counts, false);
  for (Learner* learner : {&withheld, &counts}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
  }
  EXPECT_GT(withheld.state().change_evidence, 0.0);
  EXPECT_EQ(withheld.state().change_evidence, counts.state().change_evidence);
}

}  // namespace
}  // namespace hybridcat::knowledge
