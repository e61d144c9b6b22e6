#include "hybridcat/eval/sorting/rule_change.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval::sorting {
namespace {

ObjectStream scenario() {
  Rng rng(1);
  return makeSortingMultiset(SortingScenarioOptions{}, rng).value();
}

TEST(RuleChange, ParsesAndPrintsBack) {
  const auto stream = scenario();
  const auto change = parseRuleChange("75:red-apple=rubbish-bin,red-block=fruit-basket", stream);
  ASSERT_TRUE(change) << change.error().message;
  EXPECT_EQ(change->at_object, 75u);
  ASSERT_EQ(change->new_actions.size(), 2u);
  EXPECT_EQ(change->new_actions[0], (std::pair<std::string, ActionId>{"red-apple", 2}));
  EXPECT_EQ(toString(*change, stream.actions), "75:red-apple=rubbish-bin,red-block=fruit-basket");
}

TEST(RuleChange, NamesWhatIsWrong) {
  const auto stream = scenario();
  auto message = [&](const char* text) {
    const auto change = parseRuleChange(text, stream);
    EXPECT_FALSE(change) << text;
    return change ? std::string() : change.error().message;
  };
  EXPECT_NE(message("red-apple=toy-box").find("no ':'"), std::string::npos);
  EXPECT_NE(message("0:red-apple=toy-box").find("'0'"), std::string::npos);
  EXPECT_NE(message("x:red-apple=toy-box").find("'x'"), std::string::npos);
  EXPECT_NE(message("5:").find("no TYPE=ACTION"), std::string::npos);
  EXPECT_NE(message("5:red-apple").find("no '='"), std::string::npos);
  EXPECT_NE(message("5:blue-apple=toy-box").find("'blue-apple'"), std::string::npos);
  EXPECT_NE(message("5:red-apple=oven").find("oven"), std::string::npos);
  EXPECT_NE(message("5:red-apple=toy-box,red-apple=rubbish-bin").find("twice"), std::string::npos);
}

TEST(RuleChange, GradedRewardsMoveWithTheCorrectAction) {
  const auto stream = withSecondBest(scenario(), 0.5);
  const auto change = parseRuleChange("1:red-apple=toy-box", stream).value();
  const auto changed = withRuleChange(stream, change);
  for (const StreamItem& item : changed.items) {
    if (item.type != "red-apple") continue;
    ASSERT_EQ(item.correct_action, 0u);
    // Best the toy box, second-best the action after it, the fruit basket.
    EXPECT_EQ(item.rewards, (std::vector<double>{1.0, 0.5, -1.0}));
  }
}

TEST(RuleChange, ChangesOnlyTheNamedTypesFromItsObjectOn) {
  Rng order(4);
  const auto stream = shuffled(scenario(), order);
  const auto change = parseRuleChange("40:brown-apple=fruit-basket", stream).value();
  const auto changed = withRuleChange(stream, change);
  for (std::size_t i = 0; i < stream.items.size(); ++i) {
    const bool moved = i >= 39 && stream.items[i].type == "brown-apple";
    EXPECT_EQ(changed.items[i].correct_action, moved ? 1u : stream.items[i].correct_action) << i;
  }
}

TEST(RuleChange, MeasuresBeforeAfterAndTheLastError) {
  //                         objects: 1  2  3  4  5  6  7  8
  const std::vector<char> wrong{1, 0, 1, 0, 1, 1, 0, 0};
  const auto at4 = changeMeasures(wrong, 4);
  EXPECT_EQ(at4.wrong_before, 2u);
  EXPECT_EQ(at4.wrong_after, 2u);
  EXPECT_EQ(at4.objects_to_stable, 3u);  // objects 4, 5, 6: the last error is the third
  EXPECT_EQ(changeMeasures(wrong, 7).objects_to_stable, 0u);
  EXPECT_EQ(changeMeasures(wrong, 7).wrong_before, 4u);
}

TEST(RuleChange, ExperimentsReportItForLearnerAndBaseline) {
  SortExperimentOptions options;
  options.scenario.objects = 60;
  options.permutations = 6;
  options.threads = 1;
  Rng rng(1);
  const auto multiset = makeSortingMultiset(options.scenario, rng).value();
  options.rule_change = parseRuleChange("30:red-block=rubbish-bin", multiset).value();
  const auto result = runPermutations(multiset, options).value();
  ASSERT_EQ(result.summary.wrong_after_change.count, 6u);
  ASSERT_EQ(result.summary.baseline_wrong_after_change.count, 6u);
  for (const RunRecord& run : result.runs) {
    ASSERT_TRUE(run.change && run.baseline && run.baseline_change);
    EXPECT_EQ(run.change->wrong_before + run.change->wrong_after, run.measures.wrong_actions);
    EXPECT_GE(run.change->wrong_after, 1u);  // the first red block after the change errs
    EXPECT_EQ(run.baseline_change->wrong_before + run.baseline_change->wrong_after,
              run.baseline->wrong_actions);
  }
  // The run's steps were rewarded by the changed rule.
  const auto& steps = result.runs.front().steps;
  for (std::size_t i = 29; i < steps.size(); ++i) {
    if (steps[i].type == "red-block") {
      EXPECT_EQ(steps[i].correct_action, 2u);
    }
  }
}

}  // namespace
}  // namespace hybridcat::eval::sorting
