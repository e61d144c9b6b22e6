#include "hybridcat/eval/sorting/summary_json.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/records_json.h"
#include "hybridcat/eval/sorting/rule_change.h"
#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::eval::sorting {
namespace {

TEST(SortDocument, HoldsTheOptionsTheSummaryAndEveryRun) {
  SortExperimentOptions options;
  options.permutations = 3;
  options.seed = 7;
  options.learner.theta_mc = 0.5;
  const auto multiset = drawMultiset(options, 0).value();
  const auto result = runPermutations(multiset, options).value();
  const auto document = sortDocument(result, multiset, options, false);
  EXPECT_EQ(document.at("seed"), 7);
  EXPECT_EQ(document.at("learner"), io::optionsToJson(options.learner));
  EXPECT_EQ(document.at("summary"), sortSummaryToJson(result.summary));
  ASSERT_EQ(document.at("runs").size(), 3u);
  EXPECT_EQ(document["runs"][2],
            runRecordToJson(result.runs[2], multiset.schema, multiset.actions, false));
  EXPECT_FALSE(document["runs"][0].contains("trace"));
  EXPECT_FALSE(document.contains("rule_change"));

  const auto with_steps = sortDocument(result, multiset, options, true);
  EXPECT_EQ(with_steps["runs"][0].at("trace").size(), multiset.items.size());
}

TEST(SortDocument, NamesTheRuleChange) {
  SortExperimentOptions options;
  options.permutations = 2;
  options.scenario.objects = 40;
  const auto multiset = drawMultiset(options, 0).value();
  options.rule_change = parseRuleChange("20:brown-apple=fruit-basket", multiset).value();
  const auto result = runPermutations(multiset, options).value();
  const auto document = sortDocument(result, multiset, options, false);
  EXPECT_EQ(document.at("rule_change"), toString(*options.rule_change, multiset.actions));
  EXPECT_TRUE(document.at("summary").contains("rule_change"));
}

}  // namespace
}  // namespace hybridcat::eval::sorting
