// The worked examples of the paper's boxes (section "Knowledge Management"), replayed on the
// learner with the paper's numbers. The paper's agent "has chosen" its actions in these
// boxes; where the rules would pick at random, the test sets the performed action, as a
// supervisor demonstrating it would.

#include <gtest/gtest.h>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

class PaperExamples : public ::testing::TestWithParam<const char*> {
 protected:
  Learner makeLearner(double delta_aw) {
    LearnerOptions options = LearnerOptions::preset(GetParam()).value();
    options.theta_mc = 0.3;
    options.delta_aw = delta_aw;
    // The paper's reward processing splits on every contradiction; the default's exception
    // for categories of one repeated object is tested in learner_improvements_test.cpp.
    options.contradiction = Contradiction::Split;
    return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 7)
        .value();
  }

  // Perceives `object`, performs `action` and gives `reward`; returns the decision.
  Decision teach(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
    Decision decision = learner.perceive(object).value();
    decision.action = action;
    EXPECT_TRUE(learner.reward(decision, reward).ok());
    return decision;
  }
};

// Box "In the example, the agent has chosen to sort the green apple into the fruit basket":
// no weight change on the reward (red apples agree), the similarity reaches theta_mc, the two
// merge, the color weight drops by delta_aw and the two others rise by delta_aw / 2.
TEST_P(PaperExamples, GreenAppleMergesWithRedApples) {
  Learner learner = makeLearner(0.1);
  const Decision red = teach(learner, kRedApple, kFruitBasket, Reward::Positive);

  const Decision green = learner.perceive(kGreenApple).value();
  EXPECT_TRUE(green.new_category);
  // At the initial weights: color -1, shape +1, experience 0.
  EXPECT_DOUBLE_EQ(learner.similarity(green.category, red.category), 0.0);
  Decision performed = green;
  performed.action = kFruitBasket;
  const RewardSummary summary = learner.reward(performed, Reward::Positive).value();

  EXPECT_EQ(summary.merges, 1u);
  EXPECT_FALSE(summary.split);
  EXPECT_EQ(summary.weight_adaptions, 1u);  // the merge only; the reward contradicted nothing
  EXPECT_EQ(summary.object_category, red.category);
  ASSERT_EQ(learner.categoryCount(), 1u);
  const Category* apples = learner.findCategory(red.category);
  ASSERT_NE(apples, nullptr);
  EXPECT_EQ(apples->objects, 2);
  EXPECT_EQ(apples->features[0].size(), 2u);  // red and green are Delta 2 > theta_mf apart
  EXPECT_EQ(apples->features[1].size(), 1u);
  EXPECT_EQ(apples->features[1][0].count, 2);
  EXPECT_EQ(apples->experiences[kFruitBasket], Experience::Positive);

  const auto w = learner.weights();
  EXPECT_DOUBLE_EQ(w[0], 0.9);   // color
  EXPECT_DOUBLE_EQ(w[1], 1.05);  // shape
  EXPECT_DOUBLE_EQ(w[2], 1.05);  // experience

  const auto events = learner.lastEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, Event::Kind::WeightsAdapted);
  EXPECT_EQ(events[0].cause, WeightCause::Merge);
  EXPECT_EQ(events[0].attribute, 0u);
  EXPECT_EQ(events[1].kind, Event::Kind::Merged);
  EXPECT_EQ(events[1].category, red.category);
  EXPECT_EQ(events[1].other, green.category);
}

// With theta_mc above 1/3 the same pair stays apart: the merge is the threshold's doing.
TEST_P(PaperExamples, GreenAppleStaysApartAboveOneThird) {
  LearnerOptions options = LearnerOptions::preset(GetParam()).value();
  options.theta_mc = 0.34;
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 7).value();
  teach(learner, kRedApple, kFruitBasket, Reward::Positive);
  teach(learner, kGreenApple, kFruitBasket, Reward::Positive);
  EXPECT_EQ(learner.categoryCount(), 2u);
}

// Box "Suppose ... the robot has only encountered red apples and toy blocks of various colors
// so far. Now it is presented a green apple": it gets the fruit basket by analogy with red
// apples, the toy-block category being less similar. This holds once the block merges have
// lowered the color weight.
TEST_P(PaperExamples, GreenAppleGetsFruitBasketByAnalogy) {
  Learner learner = makeLearner(0.05);
  const Decision red_apple = teach(learner, kRedApple, kFruitBasket, Reward::Positive);
  const Decision red_block = teach(learner, kRedBlock, kToyBox, Reward::Positive);
  teach(learner, kGreenBlock, kToyBox, Reward::Positive);
  // The yellow block already finds the toy box by analogy with the merged blocks.
  const Decision yellow = learner.perceive(kYellowBlock).value();
  EXPECT_EQ(yellow.rule, SelectionRule::Analogy);
  EXPECT_EQ(yellow.action, kToyBox);
  ASSERT_TRUE(learner.reward(yellow, Reward::Positive).ok());

  ASSERT_EQ(learner.categoryCount(), 2u);
  EXPECT_LT(learner.weights()[0], 1.0);
  const Category* blocks = learner.findCategory(red_block.category);
  ASSERT_NE(blocks, nullptr);
  EXPECT_EQ(blocks->objects, 3);

  const Decision green_apple = learner.perceive(kGreenApple).value();
  EXPECT_TRUE(green_apple.new_category);
  EXPECT_EQ(green_apple.rule, SelectionRule::Analogy);
  EXPECT_EQ(green_apple.action, kFruitBasket);
  EXPECT_EQ(green_apple.analogy, red_apple.category);
  EXPECT_GT(green_apple.analogy_similarity, 0.0);
  EXPECT_LT(learner.similarity(green_apple.category, red_block.category),
            learner.similarity(green_apple.category, red_apple.category));
}

// At the initial weights the paper's analogy does not exist: a green apple scores exactly 0
// against red apples (-1 + 1 + 0), which is not positive, so the choice is a random untried
// action. (hybridcat's default analogy_from=non-negative lends at 0: see
// learner_improvements_test.cpp.)
TEST(PaperReading, NoAnalogyAtInitialWeights) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::reference(), 7)
                        .value();
  Decision red = learner.perceive(kRedApple).value();
  red.action = kFruitBasket;
  ASSERT_TRUE(learner.reward(red, Reward::Positive).ok());
  const Decision green_apple = learner.perceive(kGreenApple).value();
  EXPECT_EQ(green_apple.rule, SelectionRule::Untried);
  EXPECT_DOUBLE_EQ(green_apple.most_similar_similarity, 0.0);
}

// A repeated object uses its category's own positive experience (rule 1).
TEST_P(PaperExamples, KnownObjectUsesOwnExperience) {
  Learner learner = makeLearner(0.05);
  const Decision first = teach(learner, kBrownApple, kRubbishBin, Reward::Positive);
  const Decision again = learner.perceive(kBrownApple).value();
  EXPECT_FALSE(again.new_category);
  EXPECT_EQ(again.category, first.category);
  EXPECT_EQ(again.rule, SelectionRule::OwnExperience);
  EXPECT_EQ(again.action, kRubbishBin);
}

// Reward processing: a positive against a kept negative splits the object off. Whether the
// split-off then stays apart depends on the merge-conflict reading: see the two tests below.
TEST_P(PaperExamples, ContradictingRewardSplitsTheObjectOff) {
  Learner learner = makeLearner(0.05);
  const Decision first = teach(learner, kRedApple, kToyBox, Reward::Negative);
  Decision second = learner.perceive(kRedApple).value();
  ASSERT_EQ(second.category, first.category);
  second.action = kToyBox;
  const RewardSummary summary = learner.reward(second, Reward::Positive).value();
  EXPECT_TRUE(summary.split);
  const auto events = learner.lastEvents();
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0].kind, Event::Kind::Split);
  EXPECT_EQ(events[0].other, first.category);
  // Weight adaption case 2: the attribute most responsible for the alleged similarity (color,
  // the first of the equally contributing features) loses delta_aw.
  EXPECT_EQ(events[1].kind, Event::Kind::WeightsAdapted);
  EXPECT_EQ(events[1].cause, WeightCause::Split);
  EXPECT_EQ(events[1].attribute, 0u);
  EXPECT_DOUBLE_EQ(events[1].amount, 0.05);
}

TEST(SplitReadings, RefusedConflictMergeKeepsTheSplitOff) {
  LearnerOptions options = LearnerOptions::defaults();
  options.merge_conflict = MergeConflict::Refuse;
  options.contradiction = Contradiction::Split;
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 7).value();
  Decision first = learner.perceive(kRedApple).value();
  first.action = kToyBox;
  ASSERT_TRUE(learner.reward(first, Reward::Negative).ok());
  Decision second = learner.perceive(kRedApple).value();
  second.action = kToyBox;
  const RewardSummary summary = learner.reward(second, Reward::Positive).value();
  EXPECT_TRUE(summary.split);
  EXPECT_EQ(summary.merges, 0u);
  ASSERT_EQ(learner.categoryCount(), 2u);
  EXPECT_EQ(learner.findCategory(first.category)->objects, 1);
  EXPECT_EQ(learner.findCategory(first.category)->experiences[kToyBox], Experience::Negative);
  const Category* split = learner.findCategory(summary.object_category);
  ASSERT_NE(split, nullptr);
  EXPECT_EQ(split->objects, 1);
  EXPECT_EQ(split->experiences[kToyBox], Experience::Positive);
}

// The literal reading merges across conflicts: the split-off (color and shape identical, the
// experience opposite) scores (0.95 + 1.025 - 1.025) / 3 = 0.317 >= 0.3 and merges straight
// back, the older category's negative experience winning the tie. This is one of the
// split/merge cycles behind the reference configuration's wrong actions.
TEST(SplitReadings, LiteralReadingMergesTheSplitOffBack) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::reference(), 7)
                        .value();
  Decision first = learner.perceive(kRedApple).value();
  first.action = kToyBox;
  ASSERT_TRUE(learner.reward(first, Reward::Negative).ok());
  Decision second = learner.perceive(kRedApple).value();
  second.action = kToyBox;
  const RewardSummary summary = learner.reward(second, Reward::Positive).value();
  EXPECT_TRUE(summary.split);
  EXPECT_EQ(summary.merges, 1u);
  ASSERT_EQ(learner.categoryCount(), 1u);
  EXPECT_EQ(summary.object_category, first.category);
  EXPECT_EQ(learner.findCategory(first.category)->objects, 2);
  EXPECT_EQ(learner.findCategory(first.category)->experiences[kToyBox], Experience::Negative);
}

// Reward processing: the same reward changes nothing; a neutral one keeps the other.
TEST_P(PaperExamples, SameAndNeutralRewards) {
  Learner learner = makeLearner(0.05);
  const Decision first = teach(learner, kRedApple, kToyBox, Reward::Neutral);
  EXPECT_EQ(learner.findCategory(first.category)->experiences[kToyBox], Experience::Neutral);
  Decision second = learner.perceive(kRedApple).value();
  second.action = kToyBox;
  EXPECT_TRUE(learner.reward(second, Reward::Negative)->experience_changed);
  EXPECT_EQ(learner.findCategory(first.category)->experiences[kToyBox], Experience::Negative);
  Decision third = learner.perceive(kRedApple).value();
  third.action = kToyBox;
  const RewardSummary neutral = learner.reward(third, Reward::Neutral).value();
  EXPECT_FALSE(neutral.experience_changed);
  EXPECT_FALSE(neutral.split);
  Decision fourth = learner.perceive(kRedApple).value();
  fourth.action = kToyBox;
  EXPECT_FALSE(learner.reward(fourth, Reward::Negative)->experience_changed);
  EXPECT_EQ(learner.categoryCount(), 1u);
  EXPECT_EQ(learner.findCategory(first.category)->objects, 4);
}

INSTANTIATE_TEST_SUITE_P(Presets, PaperExamples, ::testing::Values("reference", "default"));

}  // namespace
}  // namespace hybridcat::knowledge
