// repeated_surprise (docs/algorithm.md, D61): once the supervisor has been seen to lapse, the
// change detector hears one category's surprise once until another category is surprised; a
// change of the rules surprises several categories, one category's unlucky rewards stay in one.

#include <gtest/gtest.h>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner make(RepeatedSurprise repeated) {
  LearnerOptions options = LearnerOptions::defaults();
  options.repeated_surprise = repeated;
  // The surprises below are doubted rewards; D62 would keep them from the detector.
  options.doubted_surprise = DoubtedSurprise::Counts;
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 3)
      .value();
}

void act(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  ASSERT_TRUE(learner.reward(d, reward).ok());
}

// Red apples to the basket, yellow and green blocks (one category) to the toy box, each
// confirmed after the reward that taught it; with `lapse`, one negative reward of a red apple
// that the next one shows to be a lapse.
Learner taught(RepeatedSurprise repeated, bool lapse) {
  Learner learner = make(repeated);
  for (int i = 0; i < 4; ++i) {
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kYellowBlock, kToyBox, Reward::Positive);
    act(learner, kGreenBlock, kToyBox, Reward::Positive);
  }
  if (lapse) {
    act(learner, kRedApple, kFruitBasket, Reward::Negative);
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
  }
  return learner;
}

CategoryId categoryOf(const Learner& learner, const SortingObject& object) {
  Learner probe = learner;
  return probe.perceive(object).value().category;
}

TEST(RepeatedSurprise, OnceALapseWasSeenACategorysSecondSurpriseAddsNothing) {
  Learner once = taught(RepeatedSurprise::Once, true);
  Learner counts = taught(RepeatedSurprise::Counts, true);
  ASSERT_EQ(once.state().lapses_seen, 1u);
  for (Learner* learner : {&once, &counts}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
  }
  const double first = once.state().change_evidence;
  ASSERT_GT(first, 0.0);
  ASSERT_EQ(counts.state().change_evidence, first);
  const CategoryId blocks = categoryOf(once, kYellowBlock);
  EXPECT_EQ(once.state().last_surprised, blocks);
  EXPECT_EQ(counts.state().last_surprised, kNoCategory);

  for (Learner* learner : {&once, &counts}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
  }
  EXPECT_EQ(once.state().change_evidence, first);
  EXPECT_GT(counts.state().change_evidence, first);

  // Another category's surprise is heard in full.
  ASSERT_NE(categoryOf(once, kRedApple), blocks);
  act(once, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_GT(once.state().change_evidence, first);
  EXPECT_EQ(once.state().last_surprised, categoryOf(once, kRedApple));
}

TEST(RepeatedSurprise, BeforeAnyLapseEverySurpriseCounts) {
  // A supervisor never seen to slip is believed: the same surprises mark the world changed
  // with either reading, at the same reward.
  Learner once = taught(RepeatedSurprise::Once, false);
  Learner counts = taught(RepeatedSurprise::Counts, false);
  for (int i = 0; i < 3; ++i) {
    act(once, kYellowBlock, kToyBox, Reward::Negative);
    act(counts, kYellowBlock, kToyBox, Reward::Negative);
    EXPECT_EQ(once.state().change_evidence, counts.state().change_evidence) << i;
    EXPECT_EQ(once.worldChanges(), counts.worldChanges()) << i;
  }
  EXPECT_EQ(once.worldChanges(), 1u);
  EXPECT_EQ(once.state().last_surprised, kNoCategory);
}

TEST(RepeatedSurprise, TheLastSurprisedCategoryIsPartOfTheKnowledge) {
  Learner learner = taught(RepeatedSurprise::Once, true);
  act(learner, kYellowBlock, kToyBox, Reward::Negative);
  ASSERT_NE(learner.state().last_surprised, kNoCategory);
  Learner restored = Learner::fromState(learner.state()).value();
  EXPECT_EQ(restored.state(), learner.state());
  act(learner, kYellowBlock, kToyBox, Reward::Negative);
  act(restored, kYellowBlock, kToyBox, Reward::Negative);
  EXPECT_EQ(restored.state(), learner.state());

  LearnerState unknown = learner.state();
  unknown.last_surprised = unknown.next_id;
  auto refused = Learner::fromState(unknown);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("last_surprised"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::knowledge
