#include "hybridcat/eval/sorting/task_family.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval::sorting {
namespace {

TEST(TaskFamily, ContinuousValuesSumToOneAndKeepTheTrueCharacteristicLargest) {
  Rng rng(9);
  std::set<double> seen;
  for (int i = 0; i < 5000; ++i) {
    const std::size_t width = 2 + static_cast<std::size_t>(i % 3);
    const std::size_t truth = static_cast<std::size_t>(i) % width;
    std::vector<double> values(width, -1.0);
    drawFeatureValues(truth, width, FeatureNoise::Continuous, rng, values.data());
    EXPECT_NEAR(std::accumulate(values.begin(), values.end(), 0.0), 1.0, 1e-12);
    EXPECT_GE(values[truth], 0.55);
    EXPECT_LE(values[truth], 1.0);
    for (std::size_t k = 0; k < width; ++k) {
      EXPECT_GE(values[k], 0.0);
      if (k != truth) {
        EXPECT_LT(values[k], values[truth]);
      }
    }
    seen.insert(values[truth]);
  }
  EXPECT_GT(seen.size(), 4990u);  // continuous: values practically never repeat
}

TEST(TaskFamily, ExactValuesAreOneHot) {
  Rng rng(1);
  std::vector<double> values(4, 0.5);
  drawFeatureValues(2, 4, FeatureNoise::Exact, rng, values.data());
  EXPECT_EQ(values, (std::vector<double>{0, 0, 1, 0}));
}

TEST(TaskFamily, TheSortingFamilyIsThePapersScenario) {
  const TaskFamily family = findTaskFamily("sorting").value();
  EXPECT_EQ(family.schema, Schema::sortingScenario());
  EXPECT_EQ(family.actions, ActionSet::sortingScenario());
  ASSERT_EQ(family.types.size(), kSortingTypeCount);
  Rng a(3), b(3);
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    const auto type = static_cast<SortingType>(i);
    EXPECT_EQ(family.types[i].name, toString(type));
    EXPECT_EQ(family.types[i].action, correctAction(type));
  }
  // The family's multiset draws what the scenario draws.
  SortingScenarioOptions options;
  options.variant = SortingVariant::Uncertain;
  const auto scenario = makeSortingMultiset(options, a).value();
  const auto from_family = makeFamilyMultiset(family, 100, FeatureNoise::Grid, b).value();
  EXPECT_EQ(scenario, from_family);
}

TEST(TaskFamily, EveryFamilyIsConsistent) {
  std::set<std::string> names;
  for (const TaskFamily& family : taskFamilies()) {
    EXPECT_TRUE(names.insert(family.name).second) << family.name;
    EXPECT_FALSE(family.description.empty());
    std::set<std::vector<std::size_t>> looks;
    for (const TaskType& type : family.types) {
      ASSERT_EQ(type.characteristics.size(), family.schema.featureCount()) << type.name;
      for (std::size_t f = 0; f < type.characteristics.size(); ++f) {
        EXPECT_LT(type.characteristics[f], family.schema.width(f)) << type.name;
      }
      EXPECT_LT(type.action, family.actions.size()) << type.name;
      // Two types that look alike could not be told apart by any learner.
      EXPECT_TRUE(looks.insert(type.characteristics).second) << type.name;
    }
  }
  EXPECT_EQ(taskFamilies().front().name, "sorting");
}

TEST(TaskFamily, UnknownFamilyListsTheKnownOnes) {
  const auto missing = findTaskFamily("chess");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("'chess'"), std::string::npos);
  EXPECT_NE(missing.error().message.find("conjunction"), std::string::npos);
}

TEST(TaskFamily, ConjunctionNeedsBothFeatures) {
  // No one feature decides: each color and each shape goes to both the basket and the toy box.
  const TaskFamily family = findTaskFamily("conjunction").value();
  std::map<std::pair<std::size_t, std::size_t>, std::set<ActionId>> by_value;
  for (const TaskType& type : family.types) {
    for (std::size_t f = 0; f < 2; ++f) by_value[{f, type.characteristics[f]}].insert(type.action);
  }
  auto actionsOf = [&](std::size_t feature, std::size_t value) {
    return by_value[{feature, value}].size();
  };
  EXPECT_EQ(actionsOf(0, 0), 2u);  // red
  EXPECT_EQ(actionsOf(0, 1), 2u);  // green
  EXPECT_EQ(actionsOf(1, 0), 3u);  // round
  EXPECT_EQ(actionsOf(1, 1), 2u);  // square
}

TEST(TaskFamily, ALateTypeNeverComesBeforeItsPosition) {
  SortingScenarioOptions options;
  options.family = "late-type";
  Rng rng(2);
  const auto multiset = makeSortingMultiset(options, rng).value();
  ASSERT_EQ(multiset.items.size(), 100u);
  const auto late = std::count_if(multiset.items.begin(), multiset.items.end(),
                                  [](const StreamItem& item) { return item.first_position > 0; });
  EXPECT_GT(late, 10);
  std::set<std::size_t> first_seen;
  for (std::size_t run = 0; run < 50; ++run) {
    Rng order(run);
    const auto stream = shuffled(multiset, order);
    ASSERT_EQ(stream.items.size(), multiset.items.size());
    std::size_t first = stream.items.size();
    for (std::size_t i = 0; i < stream.items.size(); ++i) {
      if (stream.items[i].type == "yellow-apple") first = std::min(first, i);
    }
    EXPECT_GE(first, 59u);
    first_seen.insert(first);
  }
  EXPECT_GT(first_seen.size(), 3u);  // and it is still a random order
}

TEST(TaskFamily, ShuffleWithoutLateTypesIsUnchanged) {
  // The paper's scenario draws exactly the orders it drew before late types existed: a plain
  // Fisher-Yates with one draw per position.
  SortingScenarioOptions options;
  Rng rng(5);
  const auto multiset = makeSortingMultiset(options, rng).value();
  Rng a(11), b(11);
  const auto stream = shuffled(multiset, a);
  auto expected = multiset;
  for (std::size_t i = expected.items.size(); i > 1; --i) {
    std::swap(expected.items[i - 1], expected.items[b.uniformIndex(i)]);
  }
  EXPECT_EQ(stream, expected);
}

TEST(TaskFamily, FamiliesRefuseWhatOnlySortingHas) {
  SortingScenarioOptions options;
  options.family = "sizes";
  EXPECT_FALSE(options.validate());
  options.variant = SortingVariant::Images;
  ASSERT_TRUE(options.validate());
  EXPECT_NE(options.validate()->message.find("images"), std::string::npos);
  options.variant = SortingVariant::Exact;
  options.frequencies = {2, 1, 1, 1, 1, 1};
  ASSERT_TRUE(options.validate());
  EXPECT_NE(options.validate()->message.find("frequencies"), std::string::npos);
  options.family = "nonsense";
  options.frequencies = {1, 1, 1, 1, 1, 1};
  ASSERT_TRUE(options.validate());
}

TEST(TaskFamily, LargestRemainderCounts) {
  EXPECT_EQ(largestRemainderCounts({1, 1, 1}, 10), (std::vector<std::size_t>{4, 3, 3}));
  EXPECT_EQ(largestRemainderCounts({1, 0, 3}, 8), (std::vector<std::size_t>{2, 0, 6}));
  EXPECT_EQ(largestRemainderCounts({1, 1, 1, 1, 1, 1, 1, 1, 1}, 100).size(), 9u);
}

}  // namespace
}  // namespace hybridcat::eval::sorting
