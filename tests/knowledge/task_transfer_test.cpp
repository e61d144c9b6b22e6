#include "hybridcat/knowledge/task_transfer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hybridcat/knowledge/learner.h"
#include "learner_state.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

// A default learner that sorted each type twice: the apples for the basket end in one
// category of two combinations (red and green), the blocks in another.
Learner sortedLearner() {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 3)
                        .value();
  const std::pair<SortingObject, ActionId> shown[] = {
      {kRedApple, kFruitBasket}, {kGreenApple, kFruitBasket}, {kRedBlock, kToyBox},
      {kGreenBlock, kToyBox},    {kRedApple, kFruitBasket},   {kGreenApple, kFruitBasket},
      {kRedBlock, kToyBox},      {kGreenBlock, kToyBox}};
  for (const auto& [object, action] : shown) {
    Decision decision = learner.perceive(object).value();
    decision.action = action;
    learner.reward(decision, Reward::Positive).value();
  }
  return learner;
}

ActionSet handOver() { return ActionSet::create({"hand-over", "leave"}).value(); }

std::size_t combinationCount(const Learner& learner) {
  std::size_t count = 0;
  for (CategoryId id : learner.categoryIds()) {
    count += std::max<std::size_t>(1, learner.findCategory(id)->joints.size());
  }
  return count;
}

TEST(TaskTransfer, KeepsTheCategoriesAsFormedWithoutTheirExperiences) {
  const Learner source = sortedLearner();
  ASSERT_LT(source.categoryCount(), combinationCount(source));  // something was merged
  const LearnerState state =
      transferredState(source.state(), handOver(),
                       {TransferCategories::AsFormed, TransferWeights::Reset}, 5)
          .value();
  EXPECT_EQ(state.actions, handOver());
  EXPECT_EQ(state.step, source.step());
  ASSERT_EQ(state.categories.size(), source.categoryCount());
  for (std::size_t i = 0; i < state.categories.size(); ++i) {
    const Category& from = *source.findCategory(source.categoryIds()[i]);
    const Category& to = state.categories[i];
    EXPECT_EQ(to.id, from.id);
    EXPECT_EQ(to.features, from.features);
    EXPECT_EQ(to.objects, from.objects);
    EXPECT_EQ(to.joints.size(), from.joints.size());
    EXPECT_EQ(to.experiences, std::vector<Experience>(2, Experience::None));
  }
  EXPECT_EQ(state.weights, std::vector<double>(3, 1.0));
  EXPECT_TRUE(Learner::fromState(state).ok());
}

TEST(TaskTransfer, CombinationsBecomeCategoriesOfTheirOwn) {
  const Learner source = sortedLearner();
  const LearnerState state =
      transferredState(source.state(), handOver(), {}, 5).value();  // combinations, reset
  ASSERT_EQ(state.categories.size(), combinationCount(source));
  std::int64_t objects = 0;
  for (std::size_t i = 0; i < state.categories.size(); ++i) {
    const Category& category = state.categories[i];
    if (i > 0) {
      EXPECT_LT(state.categories[i - 1].id, category.id);
    }
    EXPECT_LT(category.id, state.next_id);
    for (const auto& vectors : category.features) EXPECT_EQ(vectors.size(), 1u);
    objects += category.objects;
  }
  EXPECT_EQ(objects, 8);
  // Each new category holds the objects of one type: a red apple fits one that no green one
  // fits.
  Learner learner = Learner::fromState(state).value();
  const Decision red = learner.perceive(kRedApple).value();
  EXPECT_FALSE(red.new_category);
  const Decision green = learner.perceive(kGreenApple).value();
  EXPECT_FALSE(green.new_category);
  EXPECT_NE(red.category, green.category);
}

// A source that founded nearly two categories per object leaves no room for the combinations'
// new ids: they are numbered anew, and the state restores.
TEST(TaskTransfer, CombinationsBeyondTheIdBoundAreNumberedAnew) {
  LearnerState state = sortedLearner().state();
  Category mixed = Category::fromObject(1, state.schema, 3, kRedApple);
  mixed.objects = 3;
  mixed.features = {{IntervalVector::point(std::vector<double>{1, 0, 0, 0}),
                     IntervalVector::point(std::vector<double>{0, 1, 0, 0}),
                     IntervalVector::point(std::vector<double>{0, 0, 0, 1})},
                    {IntervalVector::point(std::vector<double>{1, 0})}};
  mixed.features[1][0].count = 3;
  mixed.joints = {{{0, 0}, 1, {}}, {{1, 0}, 1, {}}, {{2, 0}, 1, {}}};
  mixed.experiences[kFruitBasket] = Experience::Positive;
  mixed.id = 8;
  state.categories = {mixed};
  state.step = 4;
  state.next_id = 9;  // eight categories founded in four steps: the most a learner allows
  ASSERT_TRUE(Learner::fromState(state).ok());
  const LearnerState transferred = transferredState(state, handOver(), {}, 5).value();
  ASSERT_EQ(transferred.categories.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(transferred.categories[i].id, i + 1);
  EXPECT_EQ(transferred.next_id, 4u);
  EXPECT_TRUE(Learner::fromState(transferred).ok());
}

TEST(TaskTransfer, KeepsTheFeatureWeightsWhenAsked) {
  Learner source = sortedLearner();
  LearnerState moved = source.state();
  moved.weights = {1.4, 0.4, 1.2};
  source = Learner::fromState(moved).value();
  const LearnerState kept =
      transferredState(source.state(), handOver(),
                       {TransferCategories::Combinations, TransferWeights::Keep}, 5)
          .value();
  ASSERT_EQ(kept.weights.size(), 3u);
  EXPECT_DOUBLE_EQ(kept.weights[2], 1.0);
  EXPECT_DOUBLE_EQ(kept.weights[0] + kept.weights[1], 2.0);
  EXPECT_DOUBLE_EQ(kept.weights[0] / kept.weights[1], 1.4 / 0.4);
}

TEST(TaskTransfer, TheNewTasksRewardsLeaveTheSourceAsItWas) {
  const Learner source = sortedLearner();
  const LearnerSnapshot before = snapshot(source);
  Learner second =
      Learner::fromState(transferredState(source.state(), handOver(), {}, 5).value()).value();
  for (const SortingObject& object : {kRedApple, kGreenBlock, kRedBlock, kGreenApple}) {
    Decision decision = second.perceive(object).value();
    decision.action = object[0] == 1.0 ? 0 : 1;
    second.reward(decision, Reward::Negative).value();
  }
  EXPECT_EQ(snapshot(source), before);
  EXPECT_NE(second.state().categories, source.state().categories);
}

TEST(TaskTransfer, RefusesADamagedSourceAndNamesWhatIsWrong) {
  LearnerState damaged = sortedLearner().state();
  damaged.categories.front().objects += 1;
  const auto refused = transferredState(damaged, handOver(), {}, 5);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("category"), std::string::npos) << refused.error().message;
}

// A category the new task has not rewarded yet does not merge on resemblance alone
// (untried_merge = wait, D57); the paper's reading merges it like any pair.
TEST(TaskTransfer, UntriedCategoriesWaitForTheirFirstReward) {
  // Two red apples of slightly different color that the first task never merged.
  LearnerOptions never_merging;
  never_merging.theta_mc = 1.0;
  never_merging.merge_confirmations = 0.0;
  Learner source =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), never_merging, 3)
          .value();
  const std::vector<double> red_apples[] = {{1, 0, 0, 0, 1, 0}, {0.85, 0.05, 0.05, 0.05, 1, 0}};
  for (const auto& object : red_apples) {
    Decision decision = source.perceive(object).value();
    decision.action = kFruitBasket;
    source.reward(decision, Reward::Positive).value();
  }
  ASSERT_EQ(source.categoryCount(), 2u);
  for (UntriedMerge untried : {UntriedMerge::Wait, UntriedMerge::Similarity}) {
    LearnerState state = source.state();
    state.options = LearnerOptions::defaults();
    state.options.untried_merge = untried;
    // Merging on similarity alone, as the paper does.
    state.options.merge_evidence = MergeEvidence::Similarity;
    Learner second = Learner::fromState(transferredState(state, handOver(), {}, 5).value()).value();
    Decision decision = second.perceive(red_apples[0]).value();
    decision.action = 0;
    second.reward(decision, Reward::Positive).value();
    EXPECT_EQ(second.categoryCount(), untried == UntriedMerge::Wait ? 2u : 1u) << toString(untried);
  }
}

// A category of a new task holding one kind's objects as another task saw them: every
// characteristic's interval as wide as noisy perception made it, each object counted in its
// one vector, and no experience yet.
Category wideCategory(CategoryId id, std::size_t color, std::size_t shape, std::int64_t objects) {
  const Schema schema = Schema::sortingScenario();
  std::vector<double> values(schema.valueCount(), 0.0);
  values[color] = 1.0;
  values[4 + shape] = 1.0;
  Category category = Category::fromObject(id, schema, 2, values);
  for (auto& feature : category.features) {
    for (Interval& interval : feature.front().bounds) {
      interval = interval.upper == 1.0 ? Interval{0.55, 1.0} : Interval{0.0, 0.45};
    }
    feature.front().count = objects;
  }
  category.objects = objects;
  category.joints = {{{0, 0}, objects, {}}};
  return category;
}

// The second task's knowledge: a red apple category untried, a green block one that learnt to
// be left.
LearnerState wideCategoriesState(UntriedAnalogy untried) {
  LearnerOptions options = LearnerOptions::defaults();
  options.untried_analogy = untried;
  LearnerState state =
      Learner::create(Schema::sortingScenario(), handOver(), options, 5).value().state();
  state.categories = {wideCategory(1, 0, 0, 10), wideCategory(2, 1, 1, 10)};
  state.categories[1].experiences[1] = Experience::Positive;
  state.categories[1].confirmations[1] = 1;
  state.next_id = 3;
  state.step = 20;
  return state;
}

// With wide intervals a red apple category and a green block category are alike enough
// (each characteristic 0.1 apart) for the green block's action to be lent to a red apple;
// the red apple itself is unlike a green block, and a category without experience asks as
// its object (untried_analogy = object, D58).
TEST(TaskTransfer, AnUntriedCategoryAsksForAnalogiesAsItsObject) {
  for (UntriedAnalogy untried : {UntriedAnalogy::Object, UntriedAnalogy::Category}) {
    Learner learner = Learner::fromState(wideCategoriesState(untried)).value();
    const Decision decision = learner.perceive(kRedApple).value();
    ASSERT_EQ(decision.category, 1u);
    if (untried == UntriedAnalogy::Category) {
      EXPECT_EQ(decision.rule, SelectionRule::Analogy);
      EXPECT_EQ(decision.analogy, 2u);
      EXPECT_GT(decision.analogy_similarity, 0.5);
    } else {
      EXPECT_NE(decision.rule, SelectionRule::Analogy);
    }
  }
  // A green block whose category (the newest of the two it fits) has no experience is like
  // the green blocks that were left.
  LearnerState state = wideCategoriesState(UntriedAnalogy::Object);
  state.categories.push_back(wideCategory(3, 1, 1, 4));
  state.next_id = 4;
  state.step = 30;
  Learner learner = Learner::fromState(state).value();
  const Decision decision = learner.perceive(kGreenBlock).value();
  ASSERT_EQ(decision.category, 3u);
  EXPECT_EQ(decision.rule, SelectionRule::Analogy);
  EXPECT_EQ(decision.analogy, 2u);
  EXPECT_EQ(decision.action, 1u);
}

// Two red apples seen a little differently, one failed to be handed over, the other failed
// to be left: their failures point to different actions, so they are not one kind however
// alike they look (implied_positive = conflicts, D58); the paper's merge check sees no
// experience they disagree on.
TEST(TaskTransfer, CategoriesWhoseFailuresPointApartDoNotMerge) {
  const std::vector<double> red_apples[] = {{1, 0, 0, 0, 1, 0}, {0.95, 0.05, 0, 0, 1, 0}};
  for (ImpliedPositive implied : {ImpliedPositive::Conflicts, ImpliedPositive::Off}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.implied_positive = implied;
    Learner learner = Learner::create(Schema::sortingScenario(), handOver(), options, 3).value();
    for (ActionId action : {ActionId{0}, ActionId{1}}) {
      Decision decision = learner.perceive(red_apples[action]).value();
      decision.action = action;
      learner.reward(decision, Reward::Negative).value();
    }
    EXPECT_EQ(learner.categoryCount(), implied == ImpliedPositive::Conflicts ? 2u : 1u)
        << toString(implied);
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
