// failed_retry (docs/algorithm.md, D63): from a supervisor seen to lapse, rule 3 retries a
// failed action before the untried ones where the categories alike to the object make a lapse
// the likelier story; the paper's rule 3 (`last`) tries every untried action first.

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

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
// next one. Then a brown block, new to the learner, fails in the toy box.
Learner taught(FailedRetry retry, int lapses) {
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
  act(learner, kBrownBlock, kToyBox, Reward::Negative);
  // As a long run of objects new to the learner leaves the hypotheses: shape has predicted
  // their rewards, color and both features together have not (the sets in the learner's
  // order: color, shape, both).
  LearnerState state = learner.state();
  EXPECT_EQ(state.hypothesis_scores.size(), 3u);
  state.hypothesis_scores = {-20.0, 0.0, -20.0};
  return Learner::fromState(state).value();
}

// The brown block's next decision, with the lapses the learner has seen.
Decision nextBrownBlock(FailedRetry retry, int lapses) {
  Learner learner = taught(retry, lapses);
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

}  // namespace
}  // namespace hybridcat::knowledge
