#include "hybridcat/eval/stream_run.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval {
namespace {

using sorting::correctAction;
using sorting::exactFeatures;
using sorting::SortingType;
using sorting::toString;

ObjectStream scripted(const std::vector<SortingType>& types) {
  ObjectStream stream{Schema::sortingScenario(), ActionSet::sortingScenario(), {}};
  for (SortingType type : types) {
    stream.items.push_back({exactFeatures(type), std::string(toString(type)), correctAction(type)});
  }
  return stream;
}

// One type per desired class: each type keeps its own category (no pair can reach
// theta_mc), so the desired partition holds from the start and is reached at the lower bound.
TEST(RunStream, DesiredCategoriesFormByTheLowerBound) {
  std::vector<SortingType> types;
  for (int i = 0; i < 15; ++i) {
    types.push_back(SortingType::RedApple);
    types.push_back(SortingType::BrownApple);
    types.push_back(SortingType::RedBlock);
  }
  const auto stream = scripted(types);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RunRecord run = runStream(stream, knowledge::LearnerOptions::defaults(), seed).value();
    EXPECT_EQ(run.measures.lower_bound, 3u);
    ASSERT_TRUE(run.measures.reached) << "seed " << seed;
    EXPECT_EQ(*run.measures.steps_to_desired, 3u);
    EXPECT_EQ(run.categories.size(), 3u);
    // Every wrong action is a first guess: at most two per type before the right one.
    EXPECT_LE(run.measures.wrong_actions, 6u);
  }
}

// Red and green apples share the fruit basket, but with theta_mc above 1/3 two one-hot
// categories that differ in color can never merge: the desired single category never forms.
TEST(RunStream, DesiredCategoriesCannotFormAboveOneThird) {
  std::vector<SortingType> types;
  for (int i = 0; i < 20; ++i) {
    types.push_back(SortingType::RedApple);
    types.push_back(SortingType::GreenApple);
  }
  auto options = knowledge::LearnerOptions::defaults();
  options.theta_mc = 0.9;
  options.merge_confirmations = 0.0;  // theta_mc alone decides, as in the paper (D7)
  const auto stream = scripted(types);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunRecord run = runStream(stream, options, seed).value();
    EXPECT_FALSE(run.measures.reached);
    EXPECT_EQ(run.categories.size(), 2u);
    EXPECT_EQ(run.measures.lower_bound, 1u);
  }
}

TEST(RunStream, CategoriesTheRewardsConfirmedAsOneKindMergeAboveOneThird) {
  std::vector<SortingType> types;
  for (int i = 0; i < 20; ++i) {
    types.push_back(SortingType::RedApple);
    types.push_back(SortingType::GreenApple);
  }
  auto options = knowledge::LearnerOptions::defaults();
  options.theta_mc = 0.9;  // above the apples' similarity of one third (D7)
  const auto stream = scripted(types);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunRecord run = runStream(stream, options, seed).value();
    // Both kinds went to the basket, each confirmed eight times (D54): one category.
    EXPECT_TRUE(run.measures.reached) << seed;
    EXPECT_EQ(run.categories.size(), 1u) << seed;
  }
  // Confirmed fewer times than the apples of either kind can be: never merged.
  options.merge_confirmations = 21.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    EXPECT_EQ(runStream(stream, options, seed).value().categories.size(), 2u) << seed;
  }
}

TEST(RunStream, FinalCategoriesListMemberTypes) {
  const auto stream =
      scripted({SortingType::RedApple, SortingType::RedApple, SortingType::YellowBlock});
  const RunRecord run = runStream(stream, knowledge::LearnerOptions::defaults(), 1).value();
  std::int64_t total = 0;
  for (const auto& category : run.categories) {
    for (const auto& [type, count] : category.members) total += count;
  }
  EXPECT_EQ(total, 3);
  EXPECT_EQ(run.steps.size(), 3u);
  EXPECT_EQ(run.weights.size(), 3u);
}

// The supervisor swaps the bins of every type at object 31: the learner notices it, the run
// counts each change it noticed once, at the step whose reward showed it, and a stream that
// keeps its rules shows none.
TEST(RunStream, CountsTheWorldChangesTheLearnerNoticed) {
  std::vector<SortingType> types;
  for (int i = 0; i < 10; ++i) {
    types.push_back(SortingType::RedApple);
    types.push_back(SortingType::BrownApple);
    types.push_back(SortingType::RedBlock);
  }
  const ObjectStream stationary = scripted(types);
  ObjectStream changing = stationary;
  for (const StreamItem& item : stationary.items) {
    StreamItem moved = item;
    moved.correct_action = (item.correct_action + 1) % stationary.actions.size();
    changing.items.push_back(moved);
  }
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    EXPECT_EQ(
        runStream(stationary, knowledge::LearnerOptions::defaults(), seed).value().world_changes,
        0u)
        << seed;
    const RunRecord run = runStream(changing, knowledge::LearnerOptions::defaults(), seed).value();
    EXPECT_GE(run.world_changes, 1u) << seed;
    std::uint64_t flagged = 0;
    for (const StepRecord& step : run.steps) {
      if (!step.world_changed) continue;
      ++flagged;
      EXPECT_GT(step.step, stationary.items.size()) << seed;
    }
    EXPECT_EQ(flagged, run.world_changes) << seed;
  }
}

}  // namespace
}  // namespace hybridcat::eval
