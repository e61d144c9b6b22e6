#include "hybridcat/eval/sorting/experiment.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/stream_run.h"

namespace hybridcat::eval::sorting {
namespace {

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
  const auto fixed = drawMultiset(options, 0).value();
  Rng rng = multisetRng(options.seed);
  EXPECT_EQ(fixed.items, makeSortingMultiset(options.scenario, rng).value().items);
  // Without redrawing every order presents that one multiset.
  EXPECT_EQ(drawMultiset(options, 5).value().items, fixed.items);

  options.redraw_objects = true;
  std::vector<ObjectStream> drawn;
  for (std::size_t i = 0; i < options.permutations; ++i) {
    drawn.push_back(drawMultiset(options, i).value());
    Rng own = redrawnMultisetRng(options.seed, i);
    EXPECT_EQ(drawn[i].items, makeSortingMultiset(options.scenario, own).value().items);
    // The same types in the same counts, with noise of their own.
    ASSERT_EQ(drawn[i].items.size(), fixed.items.size());
    for (std::size_t k = 0; k < drawn[i].items.size(); ++k) {
      EXPECT_EQ(drawn[i].items[k].type, fixed.items[k].type);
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
  // A source's refusal is the experiment's.
  const auto refused = runPermutations(
      [&](std::size_t order) -> Result<ObjectStream> {
        if (order == 4) return Error{ErrorCode::InvalidInput, "order 4 has no objects"};
        return drawn[order];
      },
      options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "order 4 has no objects");
}

// Each object's second-best action rewarded 0.5 (D53): the estimates look past it for the best,
// where the sign alone settles for whichever good action came first.
TEST(SortExperiment, ASecondBestActionIsLeftForTheBest) {
  SortExperimentOptions options;
  options.scenario.second_best = 0.5;
  options.permutations = 20;
  const auto graded = runSortExperiment(options).value();
  options.learner.reward_values = knowledge::RewardValues::Sign;
  const auto signs = runSortExperiment(options).value();
  EXPECT_LE(graded.summary.wrong_actions.median, 6.0);
  EXPECT_GE(graded.summary.reached_fraction, 0.9);
  EXPECT_GE(signs.summary.wrong_actions.median, 3 * graded.summary.wrong_actions.median);
  options.scenario.second_best = 1.0;
  EXPECT_FALSE(runSortExperiment(options).ok()) << "the correct action must stay the best";
}

TEST(SortExperiment, RejectsBadOptions) {
  SortExperimentOptions options;
  options.permutations = 0;
  EXPECT_FALSE(runSortExperiment(options).ok());
  options.permutations = 2;
  options.scenario.objects = 0;
  EXPECT_FALSE(runSortExperiment(options).ok());
}

TEST(SortExperiment, KeepingOneRecordSummarisesEveryRunTheSame) {
  // More orders than one batch of runPermutations, on a small multiset to stay quick.
  SortExperimentOptions options;
  options.scenario.variant = SortingVariant::Uncertain;
  options.scenario.objects = 12;
  options.permutations = 4100;
  const auto all = runSortExperiment(options).value();
  options.kept_runs = 1;
  const auto one = runSortExperiment(options).value();
  ASSERT_EQ(all.runs.size(), 4100u);
  ASSERT_EQ(one.runs.size(), 1u);
  EXPECT_EQ(one.runs[0].measures.wrong_actions, all.runs[0].measures.wrong_actions);
  EXPECT_EQ(one.runs[0].steps.size(), all.runs[0].steps.size());
  EXPECT_EQ(one.summary.runs, 4100u);
  EXPECT_EQ(one.summary.wrong_actions, all.summary.wrong_actions);
  EXPECT_EQ(one.summary.steps_to_desired, all.summary.steps_to_desired);
  EXPECT_EQ(one.summary.final_categories, all.summary.final_categories);
  EXPECT_EQ(one.summary.baseline_wrong_actions, all.summary.baseline_wrong_actions);
  EXPECT_EQ(one.summary.mean_wrong_by_cause, all.summary.mean_wrong_by_cause);
  EXPECT_EQ(one.summary.reached_fraction, all.summary.reached_fraction);
  // And the summary of the records is what was summarised as they came.
  const SortSummary again = summarise(all.runs);
  EXPECT_EQ(again.wrong_actions, all.summary.wrong_actions);
  EXPECT_EQ(again.lower_bound, all.summary.lower_bound);
  EXPECT_EQ(again.last_wrong_step, all.summary.last_wrong_step);
}

}  // namespace
}  // namespace hybridcat::eval::sorting
