#include "hybridcat/eval/records_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace hybridcat::eval {
namespace {

RunRecord twoStepRun() {
  RunRecord run;
  run.seed = 7;
  run.measures.steps = 2;
  run.measures.wrong_actions = 1;
  run.measures.steps_to_desired = 2;
  run.measures.lower_bound = 1;
  run.measures.reached = true;
  run.measures.last_wrong_step = 1;
  run.weights = {0.9, 1.2, 0.9};
  FinalCategory category;
  category.id = 3;
  category.objects = 2;
  category.members = {{"red-apple", 2}};
  category.experiences = {knowledge::Experience::None, knowledge::Experience::Positive,
                          knowledge::Experience::None};
  run.categories.push_back(category);
  StepRecord step;
  step.step = 1;
  step.type = "red-apple";
  step.decision.action = 0;
  step.correct_action = 1;
  step.wrong = true;
  step.world_changed = true;
  run.steps.push_back(step);
  run.world_changes = 1;
  return run;
}

TEST(RecordsJson, PercentilesNeverReachedAreNull) {
  const auto json = percentilesToJson({std::numeric_limits<double>::infinity(), 2, 9, 10});
  EXPECT_TRUE(json["median"].is_null());
  EXPECT_EQ(json["p10"], 2.0);
  EXPECT_EQ(json["p90"], 9.0);
}

TEST(RecordsJson, ARunByNameWithItsTraceOnlyWhenAsked) {
  const Schema schema = Schema::sortingScenario();
  const ActionSet actions = ActionSet::sortingScenario();
  const RunRecord run = twoStepRun();
  const auto json = runRecordToJson(run, schema, actions, false);
  EXPECT_EQ(json["seed"], 7);
  EXPECT_EQ(json["wrong_actions"], 1);
  EXPECT_EQ(json["world_changes"], 1);
  EXPECT_EQ(json["weights"]["shape"], 1.2);
  EXPECT_EQ(json["categories"][0]["members"]["red-apple"], 2);
  EXPECT_EQ(json["categories"][0]["experiences"]["fruit-basket"], "positive");
  EXPECT_FALSE(json.contains("trace"));
  EXPECT_FALSE(json.contains("rule_change"));
  const auto traced = runRecordToJson(run, schema, actions, true);
  ASSERT_EQ(traced["trace"].size(), 1u);
  EXPECT_EQ(traced["trace"][0]["correct_action"], "fruit-basket");
  EXPECT_EQ(traced["trace"][0]["wrong"], true);
  EXPECT_EQ(traced["trace"][0]["world_changed"], true);
}

TEST(RecordsJson, RunsCsvLeavesWhatWasNotMeasuredEmpty) {
  RunRecord measured = twoStepRun();
  measured.baseline = measured.measures;
  measured.change = ChangeMeasures{};
  measured.change->wrong_before = 1;
  measured.change->wrong_after = 4;
  measured.change->objects_to_stable = 6;
  measured.world_changes = 2;
  std::ostringstream out;
  writeRunsCsv({twoStepRun(), measured}, out);
  std::istringstream lines(out.str());
  std::string header, plain, with_change;
  std::getline(lines, header);
  std::getline(lines, plain);
  std::getline(lines, with_change);
  EXPECT_EQ(header.rfind("run,seed,steps,wrong_actions,", 0), 0u);
  EXPECT_EQ(plain, "1,7,2,1,2,1,1,1,1,,,,,,1");
  EXPECT_EQ(with_change, "2,7,2,1,2,1,1,1,1,1,1,4,6,,2");
}

}  // namespace
}  // namespace hybridcat::eval
