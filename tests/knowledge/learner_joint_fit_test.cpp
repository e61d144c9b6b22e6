// fit_test (docs/algorithm.md, D45): which objects a category admits once it holds objects that
// differ in two features.

#include <gtest/gtest.h>

#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

IntervalVector point(std::vector<double> values) { return IntervalVector::point(values); }

// Category 1: red blocks, to the toy box. Category 2, the newer: a red apple and a green block,
// both to the fruit basket, as a conjunction ("red and round, or green and square") merges
// them; its joints say which colors went with which shapes.
LearnerState conjunctionState(FitTest fit_test) {
  LearnerOptions options = LearnerOptions::defaults();
  options.fit_test = fit_test;
  LearnerState state =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 1)
          .value()
          .state();
  Category red_blocks = Category::fromObject(1, state.schema, 3, kRedBlock);
  red_blocks.experiences[kToyBox] = Experience::Positive;
  Category mixed;
  mixed.id = 2;
  mixed.objects = 2;
  mixed.features = {{point({1, 0, 0, 0}), point({0, 1, 0, 0})}, {point({1, 0}), point({0, 1})}};
  mixed.experiences.assign(3, Experience::None);
  mixed.experiences[kFruitBasket] = Experience::Positive;
  mixed.contradictions.assign(3, 0);
  if (fit_test != FitTest::PerFeature) {
    red_blocks.joints = {{{0, 0}, 1, {}}};
    mixed.joints = {{{0, 0}, 1, {}}, {{1, 1}, 1, {}}};
  }
  state.categories = {red_blocks, mixed};
  state.next_id = 3;
  state.step = 3;  // the three objects the categories hold
  return state;
}

TEST(FitTest, PerFeatureAdmitsEveryCombinationOfAMergedCategory) {
  Learner learner = Learner::fromState(conjunctionState(FitTest::PerFeature)).value();
  // Red from the apple, square from the block: it fits both; the newer takes it.
  const Decision red_block = learner.perceive(kRedBlock).value();
  EXPECT_EQ(red_block.category, 2u);
  EXPECT_EQ(red_block.action, kFruitBasket);
}

TEST(FitTest, JointFirstKeepsAConjunctionApart) {
  Learner learner = Learner::fromState(conjunctionState(FitTest::JointFirst)).value();
  const Decision red_block = learner.perceive(kRedBlock).value();
  EXPECT_EQ(red_block.category, 1u);
  EXPECT_EQ(red_block.rule, SelectionRule::OwnExperience);
  EXPECT_EQ(red_block.action, kToyBox);
}

TEST(FitTest, JointFirstFallsBackToThePapersTestAndLearnsTheCombination) {
  Learner learner = Learner::fromState(conjunctionState(FitTest::JointFirst)).value();
  // No category holds a green apple jointly; the mixed one admits it by the paper's test.
  const Decision green_apple = learner.perceive(kGreenApple).value();
  EXPECT_EQ(green_apple.category, 2u);
  EXPECT_FALSE(green_apple.new_category);
  ASSERT_TRUE(learner.reward(green_apple, Reward::Positive).ok());
  const Category& mixed = *learner.findCategory(2);
  ASSERT_EQ(mixed.joints.size(), 3u);
  EXPECT_EQ(mixed.joints.back().vectors, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_EQ(mixed.joints.back().count, 1);
  EXPECT_EQ(mixed.objects, 3);
  // The state with the new joint is sound and restores to the same learner.
  EXPECT_EQ(Learner::fromState(learner.state()).value().state(), learner.state());
}

TEST(FitTest, JointRefusesWhatNoCombinationHeld) {
  Learner learner = Learner::fromState(conjunctionState(FitTest::Joint)).value();
  const Decision green_apple = learner.perceive(kGreenApple).value();
  EXPECT_TRUE(green_apple.new_category);
}

// Splitting an object off takes it out of its joint, and a vector no joint names goes.
TEST(FitTest, ASplitTakesTheObjectOutOfItsJoint) {
  Learner learner = Learner::fromState(conjunctionState(FitTest::JointFirst)).value();
  const Decision green_block = learner.perceive(kGreenBlock).value();
  ASSERT_EQ(green_block.category, 2u);
  ASSERT_EQ(green_block.action, kFruitBasket);
  // The basket was wrong for it: the object leaves the mixed category.
  ASSERT_TRUE(learner.reward(green_block, Reward::Negative).ok());
  const Category& mixed = *learner.findCategory(2);
  EXPECT_EQ(mixed.objects, 2);
  EXPECT_EQ(mixed.joints, (std::vector<JointVector>{{{0, 0}, 1, {}}, {{1, 1}, 1, {}}}));
  EXPECT_EQ(Learner::fromState(learner.state()).value().state(), learner.state());
}

TEST(FitTest, InconsistentJointsAreRefusedByName) {
  LearnerState state = conjunctionState(FitTest::JointFirst);
  state.categories[1].joints = {{{0, 0}, 2, {}}};
  const auto learner = Learner::fromState(state);
  ASSERT_FALSE(learner.ok());
  EXPECT_NE(learner.error().message.find("joint"), std::string::npos) << learner.error().message;
  state.categories[1].joints = {{{0, 2}, 1, {}}, {{1, 1}, 1, {}}};
  EXPECT_FALSE(Learner::fromState(state).ok());
}

// Knowledge with joints restored under the paper's fit test (a replay with other options)
// drops them, and its categories admit what that test admits.
TEST(FitTest, PerFeatureRestoresJointKnowledgeWithoutTheJoints) {
  LearnerState state = conjunctionState(FitTest::JointFirst);
  state.options.fit_test = FitTest::PerFeature;
  Learner learner = Learner::fromState(state).value();
  EXPECT_TRUE(learner.findCategory(2)->joints.empty());
  EXPECT_EQ(learner.perceive(kRedBlock).value().category, 2u);
}

}  // namespace
}  // namespace hybridcat::knowledge
