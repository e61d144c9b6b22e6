// lapses (docs/algorithm.md, D51): a supervisor who now and then gives the wrong reward. A
// reward against what the object's own kind confirmed is held until the next reward of that
// category and action; with lapses = believe every reward counts at once, as the paper has it.

#include <gtest/gtest.h>

#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

LearnerOptions withLapses(Lapses lapses,
                          IdenticalChange identical_change = IdenticalChange::Category) {
  LearnerOptions options = LearnerOptions::defaults();
  options.lapses = lapses;
  options.identical_change = identical_change;
  return options;
}

Learner make(LearnerOptions options) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 3)
      .value();
}

RewardSummary act(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  return learner.reward(d, reward).value();
}

std::size_t countEvents(const Learner& learner, Event::Kind kind) {
  std::size_t n = 0;
  for (const Event& e : learner.lastEvents()) n += e.kind == kind;
  return n;
}

// Red apples to the basket and yellow blocks to the toy box, each confirmed twice after the
// reward that taught it.
Learner taught(Lapses lapses, IdenticalChange identical_change = IdenticalChange::Category) {
  Learner learner = make(withLapses(lapses, identical_change));
  for (int i = 0; i < 3; ++i) {
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kYellowBlock, kToyBox, Reward::Positive);
  }
  return learner;
}

const Category& categoryOf(const Learner& learner, const SortingObject& object) {
  Learner probe = learner;
  const Decision d = probe.perceive(object).value();
  return *learner.findCategory(d.category);
}

// Whether the learner still acts on what it was taught of the object: its own positive
// experience (rule 1), not an analogy or a guess in a category made anew.
bool stillKnows(const Learner& learner, const SortingObject& object, ActionId action) {
  Learner probe = learner;
  const Decision d = probe.perceive(object).value();
  return d.rule == SelectionRule::OwnExperience && d.action == action;
}

TEST(Lapses, ARewardAgainstAConfirmedExperienceIsHeldAndChangesNothing) {
  Learner learner = taught(Lapses::Doubt);
  const CategoryId apples = categoryOf(learner, kRedApple).id;
  EXPECT_EQ(learner.findCategory(apples)->confirmations[kFruitBasket], 3u);
  const LearnerState before = learner.state();
  const RewardSummary summary = act(learner, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_TRUE(summary.doubted);
  EXPECT_FALSE(summary.experience_changed);
  EXPECT_FALSE(summary.split);
  EXPECT_EQ(summary.object_category, apples);
  EXPECT_EQ(countEvents(learner, Event::Kind::Doubted), 1u);
  EXPECT_EQ(learner.worldChanges(), 0u);
  const Category& held = *learner.findCategory(apples);
  EXPECT_EQ(held.experiences[kFruitBasket], Experience::Positive);
  EXPECT_EQ(held.doubted[kFruitBasket], 1u);
  // Every other category and the weights are as they were.
  EXPECT_EQ(learner.categoryCount(), before.categories.size());
  EXPECT_EQ(*learner.findCategory(categoryOf(learner, kYellowBlock).id), before.categories.back());
  EXPECT_EQ(std::vector<double>(learner.weights().begin(), learner.weights().end()),
            before.weights);
  // The doubt and the counts are part of the knowledge.
  EXPECT_EQ(Learner::fromState(learner.state()).value().state(), learner.state());
}

TEST(Lapses, AConfirmationAfterADoubtShowsALapse) {
  Learner learner = taught(Lapses::Doubt);
  act(learner, kRedApple, kFruitBasket, Reward::Negative);
  const RewardSummary summary = act(learner, kRedApple, kFruitBasket, Reward::Positive);
  EXPECT_FALSE(summary.doubted);
  const Category& apples = categoryOf(learner, kRedApple);
  EXPECT_EQ(apples.doubted[kFruitBasket], 0u);
  EXPECT_EQ(apples.confirmations[kFruitBasket], 4u);
  EXPECT_EQ(learner.state().lapses_seen, 1u);
  EXPECT_EQ(learner.state().rewards_heard, 8u);
}

TEST(Lapses, ASecondContradictionCountsAsTheFirstWouldHave) {
  // With identical_change = world a category of one repeated object confirmed and then
  // contradicted twice shows a changed world, as the believing learner concludes from the
  // first contradiction.
  Learner doubting = taught(Lapses::Doubt, IdenticalChange::World);
  act(doubting, kRedApple, kFruitBasket, Reward::Negative);
  const RewardSummary second = act(doubting, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_FALSE(second.doubted);
  EXPECT_EQ(doubting.state().lapses_seen, 0u);
  Learner believing = taught(Lapses::Believe, IdenticalChange::World);
  act(believing, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_EQ(countEvents(believing, Event::Kind::Doubted), 0u);
  EXPECT_EQ(believing.worldChanges(), 1u);
  EXPECT_EQ(doubting.worldChanges(), 1u);
  EXPECT_EQ(categoryOf(doubting, kRedApple).experiences[kFruitBasket], Experience::Negative);
  EXPECT_FALSE(stillKnows(doubting, kYellowBlock, kToyBox));
}

// identical_change = category (D55): the same two contradictions say that the red apples' rule
// changed, or that the supervisor slipped twice; they relearn, and the yellow blocks, which no
// reward contradicted, keep the toy box. The change detector heard both surprises and judged
// them too few for a changed world.
TEST(Lapses, AContradictedRepeatedObjectRelearnsAloneWhenTheDetectorJudgesTheWorld) {
  Learner doubting = taught(Lapses::Doubt, IdenticalChange::Category);
  act(doubting, kRedApple, kFruitBasket, Reward::Negative);
  const RewardSummary second = act(doubting, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_FALSE(second.doubted);
  EXPECT_TRUE(second.experience_changed);
  EXPECT_EQ(doubting.worldChanges(), 0u);
  EXPECT_EQ(countEvents(doubting, Event::Kind::WorldChanged), 0u);
  EXPECT_EQ(categoryOf(doubting, kRedApple).experiences[kFruitBasket], Experience::Negative);
  EXPECT_TRUE(stillKnows(doubting, kYellowBlock, kToyBox));
  // A believing learner relearns at the first contradiction, and keeps the others as well.
  Learner believing = taught(Lapses::Believe, IdenticalChange::Category);
  act(believing, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_EQ(believing.worldChanges(), 0u);
  EXPECT_EQ(categoryOf(believing, kRedApple).experiences[kFruitBasket], Experience::Negative);
  EXPECT_TRUE(stillKnows(believing, kYellowBlock, kToyBox));
  // Without a change detector to judge the world, the contradiction itself marks it (D25).
  LearnerOptions no_detector = withLapses(Lapses::Believe, IdenticalChange::Category);
  no_detector.change_detection = ChangeDetection::Contradiction;
  Learner contradicted = make(no_detector);
  for (int i = 0; i < 3; ++i) {
    act(contradicted, kRedApple, kFruitBasket, Reward::Positive);
    act(contradicted, kYellowBlock, kToyBox, Reward::Positive);
  }
  act(contradicted, kRedApple, kFruitBasket, Reward::Negative);
  EXPECT_EQ(contradicted.worldChanges(), 1u);
  EXPECT_FALSE(stillKnows(contradicted, kYellowBlock, kToyBox));
}

TEST(Lapses, BelieveKeepsNoCounts) {
  const LearnerState state = taught(Lapses::Believe).state();
  EXPECT_EQ(state.rewards_heard, 0u);
  for (const Category& c : state.categories) {
    EXPECT_EQ(c.confirmations, std::vector<std::uint32_t>(3, 0u));
    for (const JointVector& joint : c.joints) EXPECT_TRUE(joint.agreed.empty());
  }
}

// An identical object rewarded once and then the other way: either reward may be the lapse, so
// the object relearns and the other categories keep what they know.
TEST(Lapses, AOnceRewardedObjectContradictedRelearnsWithoutAWorldChange) {
  Learner learner = make(withLapses(Lapses::Doubt));
  act(learner, kRedApple, kFruitBasket, Reward::Positive);
  act(learner, kRedApple, kFruitBasket, Reward::Positive);
  act(learner, kYellowBlock, kToyBox, Reward::Positive);
  const RewardSummary summary = act(learner, kYellowBlock, kToyBox, Reward::Negative);
  EXPECT_FALSE(summary.doubted);
  EXPECT_EQ(countEvents(learner, Event::Kind::WorldChanged), 0u);
  // The history says that the category relearned, and which.
  EXPECT_EQ(countEvents(learner, Event::Kind::Relearned), 1u);
  EXPECT_EQ(learner.lastEvents().back().category, categoryOf(learner, kYellowBlock).id);
  EXPECT_EQ(categoryOf(learner, kYellowBlock).experiences[kToyBox], Experience::Negative);
  EXPECT_EQ(categoryOf(learner, kRedApple).experiences[kFruitBasket], Experience::Positive);
  Learner believing = make(withLapses(Lapses::Believe, IdenticalChange::World));
  act(believing, kRedApple, kFruitBasket, Reward::Positive);
  act(believing, kRedApple, kFruitBasket, Reward::Positive);
  act(believing, kYellowBlock, kToyBox, Reward::Positive);
  act(believing, kYellowBlock, kToyBox, Reward::Negative);
  EXPECT_EQ(countEvents(believing, Event::Kind::WorldChanged), 1u);
  EXPECT_EQ(countEvents(believing, Event::Kind::Relearned), 0u);  // the world changed instead
}

// Category 2 holds red apples, whose rewards confirmed the basket, and a green block that came
// in with a merge and was never rewarded in it. The red apple's contradiction is doubted; the
// green block's is not: it may simply not belong, and the paper splits it off.
LearnerState mixedState() {
  LearnerState state = make(withLapses(Lapses::Doubt)).state();
  Category mixed = Category::fromObject(1, state.schema, 3, kRedApple);
  mixed.objects = 4;
  mixed.features = {{IntervalVector::point(std::vector<double>{1, 0, 0, 0}),
                     IntervalVector::point(std::vector<double>{0, 1, 0, 0})},
                    {IntervalVector::point(std::vector<double>{1, 0}),
                     IntervalVector::point(std::vector<double>{0, 1})}};
  mixed.features[0][0].count = 3;
  mixed.features[1][0].count = 3;
  mixed.joints = {{{0, 0}, 3, {0, 2, 0}}, {{1, 1}, 1, {}}};
  mixed.experiences[kFruitBasket] = Experience::Positive;
  mixed.confirmations[kFruitBasket] = 3;
  state.categories = {mixed};
  state.next_id = 2;
  state.step = 4;
  return state;
}

TEST(Lapses, OnlyAKindThatConfirmedTheExperienceIsDoubted) {
  Learner red = Learner::fromState(mixedState()).value();
  EXPECT_TRUE(act(red, kRedApple, kFruitBasket, Reward::Negative).doubted);
  Learner green = Learner::fromState(mixedState()).value();
  const RewardSummary summary = act(green, kGreenBlock, kFruitBasket, Reward::Negative);
  EXPECT_FALSE(summary.doubted);
  EXPECT_TRUE(summary.split);
}

TEST(Lapses, WithEveryActionFailedTheLeastConfirmedFailureIsRetried) {
  LearnerState state = make(withLapses(Lapses::Doubt)).state();
  Category block = Category::fromObject(1, state.schema, 3, kRedBlock);
  block.experiences.assign(3, Experience::Negative);
  block.confirmations = {1, 3, 2};
  state.categories = {block};
  state.next_id = 2;
  state.step = 1;
  for (int trial = 0; trial < 5; ++trial) {
    Learner learner = Learner::fromState(state).value();
    const Decision d = learner.perceive(kRedBlock).value();
    EXPECT_EQ(d.rule, SelectionRule::AllNegative);
    EXPECT_EQ(d.action, kToyBox);
    state.rng = learner.state().rng;  // another draw next time
  }
}

// A slip on the right action's first reward leaves it failed as often as the wrong ones. With
// failed_ties = hypotheses (D56) the categories alike to the object in some set of features say
// which of the equally failed actions to retry: the green blocks, blocks too, go to the toy box.
TEST(Lapses, AmongEquallyFailedActionsTheAlikeCategoriesChoose) {
  for (const FailedTies ties : {FailedTies::Hypotheses, FailedTies::Uniform}) {
    LearnerOptions options = withLapses(Lapses::Doubt);
    options.failed_ties = ties;
    LearnerState state = make(options).state();
    Category red = Category::fromObject(1, state.schema, 3, kRedBlock);
    red.experiences.assign(3, Experience::Negative);
    red.confirmations = {1, 1, 1};
    Category green = Category::fromObject(2, state.schema, 3, kGreenBlock);
    green.objects = 3;
    green.features[0][0].count = 3;
    green.features[1][0].count = 3;
    green.experiences[kToyBox] = Experience::Positive;
    green.confirmations[kToyBox] = 3;
    state.categories = {red, green};
    state.next_id = 3;
    state.step = 6;
    ASSERT_TRUE(Learner::fromState(state).ok()) << Learner::fromState(state).error().message;
    std::size_t toy_box = 0;
    const int trials = 20;
    for (int trial = 0; trial < trials; ++trial) {
      Learner learner = Learner::fromState(state).value();
      const Decision d = learner.perceive(kRedBlock).value();
      EXPECT_EQ(d.rule, SelectionRule::AllNegative);
      toy_box += d.action == kToyBox;
      state.rng = learner.state().rng;  // another draw next time
    }
    if (ties == FailedTies::Hypotheses) {
      EXPECT_EQ(toy_box, static_cast<std::size_t>(trials));
    } else {
      EXPECT_LT(toy_box, static_cast<std::size_t>(trials));  // a third of the draws, by chance
      EXPECT_GT(toy_box, 0u);
    }
  }
}

TEST(Lapses, DamagedCountsAreRefusedByName) {
  LearnerState state = taught(Lapses::Doubt).state();
  LearnerState twice = state;
  twice.categories.front().doubted[kFruitBasket] = 2;
  auto refused = Learner::fromState(twice);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("doubt"), std::string::npos) << refused.error().message;
  LearnerState of_nothing = state;
  of_nothing.categories.front().doubted[kRubbishBin] = 1;  // no experience with the bin
  EXPECT_FALSE(Learner::fromState(of_nothing).ok());
  LearnerState short_counts = state;
  short_counts.categories.front().confirmations.pop_back();
  EXPECT_FALSE(Learner::fromState(short_counts).ok());
  LearnerState more_lapses = state;
  more_lapses.lapses_seen = more_lapses.rewards_heard + 1;
  refused = Learner::fromState(more_lapses);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("lapses"), std::string::npos) << refused.error().message;
}

}  // namespace
}  // namespace hybridcat::knowledge
