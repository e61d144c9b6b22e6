// doubted_surprise (docs/algorithm.md, D62): once the supervisor has been seen to lapse, a
// reward held as a possible lapse says nothing to the change detector until the next reward of
// its category and action upholds it. doubt_settled_by (D64): only the next reward of an
// object of the doubted one's kind settles it.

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
Learner taught(DoubtedSurprise doubted,
               bool lapse,
               DoubtSettledBy settled_by = DoubtSettledBy::SameKind) {
  LearnerOptions options = LearnerOptions::defaults();
  options.doubted_surprise = doubted;
  options.doubt_settled_by = settled_by;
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

// The blocks' category holds two kinds, each of which confirmed the toy box. A slip on a
// yellow block, then one on a green block: with same-kind the green block's contradiction takes
// the doubt over instead of upholding the yellow one's, and neither kind loses the toy box.
TEST(DoubtSettledBy, AnotherKindsContradictionTakesTheDoubtOver) {
  Learner same_kind = taught(DoubtedSurprise::Withheld, true, DoubtSettledBy::SameKind);
  Learner next_reward = taught(DoubtedSurprise::Withheld, true, DoubtSettledBy::NextReward);
  const double before = same_kind.state().change_evidence;
  const std::size_t categories = same_kind.categoryCount();
  ASSERT_EQ(next_reward.categoryCount(), categories);
  for (Learner* learner : {&same_kind, &next_reward}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
    act(*learner, kGreenBlock, kToyBox, Reward::Negative);
  }
  // D51 reads the green block's reward as upholding the yellow one's: the green blocks are
  // split off, their toy box failed.
  EXPECT_EQ(next_reward.categoryCount(), categories + 1);
  Learner probe_next = next_reward;
  const Decision green = probe_next.perceive(kGreenBlock).value();
  EXPECT_EQ(probe_next.findCategory(green.category)->experiences[kToyBox], Experience::Negative);
  // Same-kind keeps one category that still sends both kinds to the toy box, and the second
  // contradiction in a row was heard by the change detector (D62 withheld the first).
  EXPECT_EQ(same_kind.categoryCount(), categories);
  EXPECT_GT(same_kind.state().change_evidence, before);
  EXPECT_EQ(same_kind.worldChanges(), 0u);
  for (const SortingObject& block : {kYellowBlock, kGreenBlock}) {
    Learner probe = same_kind;
    EXPECT_EQ(probe.perceive(block).value().action, kToyBox);
  }
  // The doubt is now the green blocks': their next reward shows it a lapse.
  const std::uint64_t lapses = same_kind.state().lapses_seen;
  act(same_kind, kGreenBlock, kToyBox, Reward::Positive);
  EXPECT_EQ(same_kind.state().lapses_seen, lapses + 1);
  EXPECT_EQ(Learner::fromState(same_kind.state()).value().state(), same_kind.state());
}

TEST(DoubtSettledBy, TheDoubtedKindsOwnNextContradictionUpholdsIt) {
  Learner learner = taught(DoubtedSurprise::Withheld, true, DoubtSettledBy::SameKind);
  const std::size_t categories = learner.categoryCount();
  act(learner, kYellowBlock, kToyBox, Reward::Negative);
  act(learner, kYellowBlock, kToyBox, Reward::Negative);
  // Upheld: the yellow blocks go their own way, the green ones keep the toy box.
  EXPECT_EQ(learner.categoryCount(), categories + 1);
  Learner probe = learner;
  EXPECT_EQ(probe.perceive(kGreenBlock).value().action, kToyBox);
}

TEST(DoubtSettledBy, BeforeAnyLapseTheNextRewardSettlesTheDoubt) {
  Learner same_kind = taught(DoubtedSurprise::Withheld, false, DoubtSettledBy::SameKind);
  Learner next_reward = taught(DoubtedSurprise::Withheld, false, DoubtSettledBy::NextReward);
  for (Learner* learner : {&same_kind, &next_reward}) {
    act(*learner, kYellowBlock, kToyBox, Reward::Negative);
    act(*learner, kGreenBlock, kToyBox, Reward::Negative);
  }
  // The green block's contradiction upheld the yellow one's doubt under either reading.
  EXPECT_EQ(same_kind.categoryCount(), next_reward.categoryCount());
  EXPECT_EQ(same_kind.state().change_evidence, next_reward.state().change_evidence);
  EXPECT_EQ(same_kind.state().lapses_seen, 0u);
  Learner probe_same = same_kind, probe_next = next_reward;
  EXPECT_EQ(probe_same.perceive(kGreenBlock).value().action,
            probe_next.perceive(kGreenBlock).value().action);
}

}  // namespace
}  // namespace hybridcat::knowledge
