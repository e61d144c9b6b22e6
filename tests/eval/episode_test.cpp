#include "hybridcat/eval/episode.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sort_experiment.h"
#include "hybridcat/eval/sorting_scenario.h"

namespace hybridcat::eval {
namespace {

ObjectStream scripted(const std::vector<SortingType>& types) {
  ObjectStream stream{
      knowledge::Schema::sortingScenario(), knowledge::ActionSet::sortingScenario(), {}};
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
  const auto stream = scripted(types);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunRecord run = runStream(stream, options, seed).value();
    EXPECT_FALSE(run.measures.reached);
    EXPECT_EQ(run.categories.size(), 2u);
    EXPECT_EQ(run.measures.lower_bound, 1u);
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

TEST(SortExperiment, SameNumbersWhateverTheThreadCount) {
  SortExperimentOptions options;
  options.scenario.variant = SortingVariant::Uncertain;
  options.permutations = 12;
  options.threads = 1;
  const auto one = runSortExperiment(options).value();
  options.threads = 4;
  const auto four = runSortExperiment(options).value();
  ASSERT_EQ(one.runs.size(), four.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].measures.wrong_actions, four.runs[i].measures.wrong_actions);
    EXPECT_EQ(one.runs[i].measures.steps_to_desired, four.runs[i].measures.steps_to_desired);
    EXPECT_EQ(one.runs[i].weights, four.runs[i].weights);
  }
  EXPECT_EQ(one.summary.wrong_actions, four.summary.wrong_actions);
}

TEST(SortExperiment, RedrawnObjectsGiveEveryOrderItsOwnMultiset) {
  SortExperimentOptions options;
  options.scenario.variant = SortingVariant::Uncertain;
  options.permutations = 6;
  options.seed = 3;
  const auto fixed = makeExperimentMultisets(options).value();
  ASSERT_EQ(fixed.size(), 1u);
  Rng rng = multisetRng(options.seed);
  EXPECT_EQ(fixed[0].items, makeSortingMultiset(options.scenario, rng).value().items);

  options.redraw_objects = true;
  const auto drawn = makeExperimentMultisets(options).value();
  ASSERT_EQ(drawn.size(), 6u);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    // The same types in the same counts, with noise of their own.
    ASSERT_EQ(drawn[i].items.size(), fixed[0].items.size());
    for (std::size_t k = 0; k < drawn[i].items.size(); ++k) {
      EXPECT_EQ(drawn[i].items[k].type, fixed[0].items[k].type);
    }
    if (i > 0) {
      EXPECT_NE(drawn[i].items, drawn[i - 1].items);
    }
  }

  // Order i presents multiset i, shuffled and learned as runPermutations() documents.
  const auto result = runSortExperiment(options).value();
  ASSERT_EQ(result.runs.size(), 6u);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    Rng order = orderRng(options.seed, i);
    const auto alone =
        runStream(shuffled(drawn[i], order), options.learner, learnerSeed(options.seed, i)).value();
    EXPECT_EQ(result.runs[i].measures.wrong_actions, alone.measures.wrong_actions);
    EXPECT_EQ(result.runs[i].weights, alone.weights);
  }
  // A multiset count that is neither one nor one per order is refused.
  EXPECT_FALSE(runPermutations(std::vector<ObjectStream>(2, drawn[0]), options).ok());
}

TEST(SortExperiment, RejectsBadOptions) {
  SortExperimentOptions options;
  options.permutations = 0;
  EXPECT_FALSE(runSortExperiment(options).ok());
  options.permutations = 2;
  options.scenario.objects = 0;
  EXPECT_FALSE(runSortExperiment(options).ok());
}

}  // namespace
}  // namespace hybridcat::eval
