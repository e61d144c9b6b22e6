// failed_retry (docs/algorithm.md, D63): from a supervisor seen to lapse, rule 3 retries a
// failed action before the untried ones where the categories alike to the object make a lapse
// the likelier story; the paper's rule 3 (`last`) tries every untried action first. With
// `record` (D65) the rewards that confirmed the action for the kind before it failed weigh
// the failures up.

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

// Of a color no category holds: only its shape likens it to what the learner knows.
constexpr SortingObject kBrownBlock{0, 0, 0, 1, 0, 1};

void act(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  ASSERT_TRUE(learner.reward(d, reward).ok());
}

// Green, yellow and red blocks to the toy box, red and green apples to the basket, each many times;
// with `lapses`, that many rewards of the blocks given the wrong way round, each undone by the
// next one. Then a brown block, new to the learner, is rewarded in the toy box as `brown` says:
// by default it fails there.
Learner taught(FailedRetry retry,
               int lapses,
               const std::vector<Reward>& brown = {Reward::Negative}) {
  LearnerOptions options = LearnerOptions::defaults();
  options.failed_retry = retry;
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 5).value();
  for (int i = 0; i < 6; ++i) {
    act(learner, kGreenBlock, kToyBox, Reward::Positive);
    act(learner, kYellowBlock, kToyBox, Reward::Positive);
    act(learner, kRedBlock, kToyBox, Reward::Positive);
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kGreenApple, kFruitBasket, Reward::Positive);
  }
  for (int i = 0; i < lapses; ++i) {
    act(learner, kGreenBlock, kToyBox, Reward::Negative);
    act(learner, kGreenBlock, kToyBox, Reward::Positive);
  }
  for (const Reward reward : brown) act(learner, kBrownBlock, kToyBox, reward);
  // As a long run of objects new to the learner leaves the hypotheses: shape has predicted
  // their rewards, color and both features together have not (the sets in the learner's
  // order: color, shape, both).
  LearnerState state = learner.state();
  EXPECT_EQ(state.hypothesis_scores.size(), 3u);
  state.hypothesis_scores = {-20.0, 0.0, -20.0};
  return Learner::fromState(state).value();
}

// The brown block's next decision, with the lapses the learner has seen.
Decision nextBrownBlock(FailedRetry retry,
                        int lapses,
                        const std::vector<Reward>& brown = {Reward::Negative}) {
  Learner learner = taught(retry, lapses, brown);
  EXPECT_EQ(learner.state().lapses_seen, static_cast<std::uint64_t>(lapses));
  EXPECT_EQ(learner.worldChanges(), 0u);
  return learner.perceive(kBrownBlock).value();
}

TEST(FailedRetry, AFailureAgainstEveryAlikeCategoryIsRetriedFromASupervisorWhoLapses) {
  const Decision d = nextBrownBlock(FailedRetry::Likelier, 4);
  EXPECT_EQ(d.rule, SelectionRule::RetryFailed);
  EXPECT_EQ(d.action, kToyBox);
}

TEST(FailedRetry, ThePapersRuleThreeTriesTheUntriedFirst) {
  // The same learner as above, with `last`; and with `likelier` before any lapse was seen.
  for (const auto& [retry, lapses] :
       {std::pair{FailedRetry::Last, 4}, {FailedRetry::Likelier, 0}}) {
    const Decision d = nextBrownBlock(retry, lapses);
    EXPECT_EQ(d.rule, SelectionRule::Untried) << lapses;
    EXPECT_NE(d.action, kToyBox) << lapses;
  }
}

// The brown block was rewarded four times in the toy box, then failed there three times (the
// first doubted, the second upholding it, which splits it off into a category of its own, the
// third confirming that failure). Weighed alone, two failures in its new category are too
// unlikely lapses to retry; with one of them weighed against the rewards its kind had before,
// the alike blocks make the toy box likelier right than an untried action.
const std::vector<Reward> kConfirmedThenFailed{Reward::Positive, Reward::Positive, Reward::Positive,
                                               Reward::Positive, Reward::Negative, Reward::Negative,
                                               Reward::Negative};

TEST(FailedRetry, FailuresAfterAKindsConfirmationsAreWeighedAgainstThem) {
  const Decision record = nextBrownBlock(FailedRetry::Record, 1, kConfirmedThenFailed);
  EXPECT_EQ(record.rule, SelectionRule::RetryFailed);
  EXPECT_EQ(record.action, kToyBox);
  const Decision likelier = nextBrownBlock(FailedRetry::Likelier, 1, kConfirmedThenFailed);
  EXPECT_EQ(likelier.rule, SelectionRule::Untried);
  EXPECT_NE(likelier.action, kToyBox);
}

TEST(FailedRetry, TheOverturnedRewardsAreKeptWithTheKind) {
  const LearnerState state = taught(FailedRetry::Record, 1, kConfirmedThenFailed).state();
  std::size_t counted = 0;
  for (const Category& category : state.categories) {
    for (const JointVector& joint : category.joints) {
      if (joint.overturned.empty()) continue;
      ++counted;
      EXPECT_EQ(joint.overturned[kToyBox], 1u);
      EXPECT_EQ(category.experiences[kToyBox], Experience::Negative);
    }
  }
  EXPECT_EQ(counted, 1u);
  EXPECT_EQ(Learner::fromState(state).value().state(), state);
  // `likelier` keeps no such count.
  const LearnerState plain = taught(FailedRetry::Likelier, 1, kConfirmedThenFailed).state();
  for (const Category& category : plain.categories) {
    for (const JointVector& joint : category.joints) EXPECT_TRUE(joint.overturned.empty());
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
