#include "hybridcat/eval/sorting/transfer.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval::sorting {
namespace {

TaskFamily sortingFamily() { return findTaskFamily("sorting").value(); }

TEST(Transfer, HandOverTasksAreTheCharacteristicsThatSplitTheTypes) {
  std::vector<std::string> names;
  for (const HandOverTask& task : handOverTasks(sortingFamily())) names.push_back(toString(task));
  EXPECT_EQ(names,
            (std::vector<std::string>{"color=red", "color=green", "color=yellow", "color=brown",
                                      "shape=circular", "shape=rectangular"}));
}

TEST(Transfer, ParsingNamesWhatIsWrong) {
  const TaskFamily family = sortingFamily();
  EXPECT_EQ(toString(parseHandOverTask("shape=circular", family).value()), "shape=circular");
  const auto no_equals = parseHandOverTask("red", family);
  ASSERT_FALSE(no_equals.ok());
  EXPECT_NE(no_equals.error().message.find("FEATURE=CHARACTERISTIC"), std::string::npos);
  const auto feature = parseHandOverTask("size=large", family);
  ASSERT_FALSE(feature.ok());
  EXPECT_NE(feature.error().message.find("no feature 'size' (known: color, shape)"),
            std::string::npos)
      << feature.error().message;
  const auto characteristic = parseHandOverTask("color=blue", family);
  ASSERT_FALSE(characteristic.ok());
  EXPECT_NE(characteristic.error().message.find("no characteristic 'blue'"), std::string::npos)
      << characteristic.error().message;
}

TEST(Transfer, TheSecondTaskRewardsByTheTypesCharacteristic) {
  const TaskFamily family = sortingFamily();
  Rng rng(4);
  const ObjectStream multiset = makeFamilyMultiset(family, 60, FeatureNoise::Grid, rng).value();
  const ObjectStream second =
      handOverStream(multiset, family, parseHandOverTask("color=red", family).value()).value();
  EXPECT_EQ(second.actions.names(), (std::vector<std::string>{"hand-over", "leave"}));
  ASSERT_EQ(second.items.size(), multiset.items.size());
  for (std::size_t i = 0; i < second.items.size(); ++i) {
    const StreamItem& item = second.items[i];
    EXPECT_EQ(item.values, multiset.items[i].values);
    const bool red = item.type == "red-apple" || item.type == "red-block";
    EXPECT_EQ(item.correct_action, red ? 0u : 1u) << item.type;
  }
  ObjectStream unknown = multiset;
  unknown.items.front().type = "blue-apple";
  const auto refused =
      handOverStream(unknown, family, parseHandOverTask("color=red", family).value());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("'blue-apple'"), std::string::npos);
}

TEST(Transfer, AnExperimentComparesBothStartsOnTheSameOrders) {
  TransferExperimentOptions options;
  options.first.permutations = 6;
  options.first.scenario.variant = SortingVariant::Uncertain;
  options.second = parseHandOverTask("color=green", sortingFamily()).value();
  options.first.threads = 1;
  const TransferExperimentResult one = runTransferExperiment(options).value();
  options.first.threads = 2;
  const TransferExperimentResult two = runTransferExperiment(options).value();
  ASSERT_EQ(one.runs.size(), 6u);
  const TransferSummary& s = one.summary;
  EXPECT_EQ(s.transfer_better + s.equal + s.transfer_worse, 6u);
  EXPECT_EQ(s.baseline_wrong.count, 6u);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    // The result does not depend on the threads, and the first task is the sort experiment's.
    EXPECT_EQ(one.runs[i].transferred.wrong_actions, two.runs[i].transferred.wrong_actions);
    EXPECT_EQ(one.runs[i].from_scratch.wrong_actions, two.runs[i].from_scratch.wrong_actions);
    EXPECT_EQ(one.runs[i].first.steps, 100u);
    EXPECT_EQ(one.runs[i].transferred.steps, 100u);
    EXPECT_GT(one.runs[i].categories_transferred, 0u);
  }
  SortExperimentOptions sort = options.first;
  sort.permutations = 6;
  const SortExperimentResult sorted = runSortExperiment(sort).value();
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].first.wrong_actions, sorted.runs[i].measures.wrong_actions);
  }
}

TEST(Transfer, RefusesTheImagesVariantAndMiscoloredObjects) {
  TransferExperimentOptions options;
  options.first.permutations = 2;
  options.second = {"color", "red"};
  options.first.scenario.variant = SortingVariant::Images;
  EXPECT_FALSE(runTransferExperiment(options).ok());
  options.first.scenario.variant = SortingVariant::Exact;
  options.first.scenario.miscolor = 0.1;
  const auto refused = runTransferExperiment(options);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("miscolor"), std::string::npos) << refused.error().message;
}

}  // namespace
}  // namespace hybridcat::eval::sorting
