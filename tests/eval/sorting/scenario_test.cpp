#include "hybridcat/eval/sorting/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace hybridcat::eval::sorting {
namespace {

TEST(SortingScenario, RewardsAsThePaperStates) {
  const auto actions = ActionSet::sortingScenario();
  EXPECT_EQ(actions.name(correctAction(SortingType::RedApple)), "fruit-basket");
  EXPECT_EQ(actions.name(correctAction(SortingType::GreenApple)), "fruit-basket");
  EXPECT_EQ(actions.name(correctAction(SortingType::BrownApple)), "rubbish-bin");
  for (auto block : {SortingType::RedBlock, SortingType::GreenBlock, SortingType::YellowBlock}) {
    EXPECT_EQ(actions.name(correctAction(block)), "toy-box");
  }
}

TEST(SortingScenario, ExactFeaturesAreOneHot) {
  EXPECT_EQ(exactFeatures(SortingType::RedApple), (std::vector<double>{1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(exactFeatures(SortingType::YellowBlock), (std::vector<double>{0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(exactFeatures(SortingType::BrownApple), (std::vector<double>{0, 0, 0, 1, 1, 0}));
}

TEST(SortingScenario, UncertainFeaturesStayCorrectlyClassified) {
  Rng rng(4);
  for (int i = 0; i < 2000; ++i) {
    const auto type = static_cast<SortingType>(i % 6);
    const auto exact = exactFeatures(type);
    const auto values = uncertainFeatures(type, rng);
    for (auto [begin, end] : {std::pair{0, 4}, std::pair{4, 6}}) {
      double sum = 0.0;
      for (int k = begin; k < end; ++k) {
        sum += values[static_cast<std::size_t>(k)];
        const double quanta = values[static_cast<std::size_t>(k)] * 20.0;
        EXPECT_NEAR(quanta, std::round(quanta), 1e-9);  // on the 0.05 grid
      }
      EXPECT_NEAR(sum, 1.0, 1e-9);
      const auto argmax = std::max_element(values.begin() + begin, values.begin() + end);
      const auto truth = std::max_element(exact.begin() + begin, exact.begin() + end);
      EXPECT_EQ(argmax - values.begin(), truth - exact.begin());
      EXPECT_GE(*argmax, 0.6 - 1e-12);
      EXPECT_LE(*argmax, 0.95 + 1e-12);
    }
  }
}

TEST(SortingScenario, TypeCountsByLargestRemainder) {
  SortingScenarioOptions options;
  options.objects = 100;
  EXPECT_EQ(typeCounts(options), (std::array<std::size_t, 6>{17, 17, 17, 17, 16, 16}));
  options.frequencies = {2, 2, 1, 1, 1, 1};
  options.objects = 10;
  EXPECT_EQ(typeCounts(options), (std::array<std::size_t, 6>{3, 3, 1, 1, 1, 1}));
  options.frequencies = {0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(options.validate());
}

TEST(SortingScenario, ShuffleIsAPermutation) {
  Rng rng(1);
  SortingScenarioOptions options;
  options.variant = SortingVariant::Uncertain;
  const auto multiset = makeSortingMultiset(options, rng).value();
  Rng order(9);
  const auto permuted = shuffled(multiset, order);
  EXPECT_NE(permuted.items, multiset.items);
  auto key = [](const StreamItem& item) { return item.type + std::to_string(item.values[0]); };
  std::multiset<std::string> a, b;
  for (const auto& item : multiset.items) a.insert(key(item));
  for (const auto& item : permuted.items) b.insert(key(item));
  EXPECT_EQ(a, b);
}

TEST(SortingScenario, ImagesVariantPerceivesRenderedObjects) {
  Rng rng(1);
  SortingScenarioOptions options;
  options.variant = SortingVariant::Images;
  options.objects = 12;
  auto multiset = makeSortingMultiset(options, rng);
  ASSERT_TRUE(multiset.ok()) << multiset.error().message;
  ASSERT_EQ(multiset->items.size(), 12u);
  std::size_t right = 0;
  for (const StreamItem& item : multiset->items) {
    ASSERT_TRUE(multiset->schema.validateObject(item.values).ok());
    const auto type = fromString<SortingType>(item.type).value();
    const std::vector<double> exact = exactFeatures(type);
    // The perceived color and shape agree with the type's exact one-hot features.
    const auto top = [&](std::size_t from, std::size_t count) {
      return std::max_element(item.values.begin() + static_cast<std::ptrdiff_t>(from),
                              item.values.begin() + static_cast<std::ptrdiff_t>(from + count)) -
             item.values.begin();
    };
    const auto exact_top = [&](std::size_t from, std::size_t count) {
      return std::max_element(exact.begin() + static_cast<std::ptrdiff_t>(from),
                              exact.begin() + static_cast<std::ptrdiff_t>(from + count)) -
             exact.begin();
    };
    right += top(0, 4) == exact_top(0, 4) && top(4, 2) == exact_top(4, 2);
  }
  EXPECT_GE(right, 11u);
  // The same seed renders and perceives the same objects.
  Rng again(1);
  EXPECT_EQ(*makeSortingMultiset(options, again), *multiset);
}

}  // namespace
}  // namespace hybridcat::eval::sorting
