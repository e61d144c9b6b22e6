#include "hybridcat/knowledge/category.h"

#include <gtest/gtest.h>

#include <vector>

namespace hybridcat::knowledge {
namespace {

// The example graph of the paper (category s_3): colors [0.7,0,0,0.3] twice and [0,1,0,0]
// once; form [0-0.2; 0.8-1] for all three objects; a positive experience with Action1.
Category exampleGraphS3() {
  Category s3;
  s3.id = 3;
  s3.objects = 3;
  s3.features = {
      {{{{0, 0}, {1, 1}, {0, 0}, {0, 0}}, 1}, {{{0.7, 0.7}, {0, 0}, {0, 0}, {0.3, 0.3}}, 2}},
      {{{{0, 0.2}, {0.8, 1}}, 3}}};
  s3.experiences = {Experience::Positive, Experience::None, Experience::None};
  return s3;
}

TEST(Category, PaperExampleGraphOccurrenceProbabilities) {
  const Category s3 = exampleGraphS3();
  EXPECT_DOUBLE_EQ(s3.probability(0, 0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s3.probability(0, 1), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s3.probability(1, 0), 3.0 / 3.0);
}

TEST(Category, PaperFitExample) {
  const Schema schema = Schema::sortingScenario();
  const Category s3 = exampleGraphS3();
  const std::vector<double> fitting{0.7, 0, 0, 0.3, 0.1, 0.9};
  const std::vector<double> not_fitting{0.2, 0, 0, 0.8, 0.1, 0.9};
  EXPECT_TRUE(fits(s3, schema, fitting));
  EXPECT_FALSE(fits(s3, schema, not_fitting));
}

TEST(Category, FitNeedsEveryFeature) {
  const Schema schema = Schema::sortingScenario();
  const Category s3 = exampleGraphS3();
  const std::vector<double> color_fits_form_not{0.7, 0, 0, 0.3, 0.5, 0.5};
  EXPECT_FALSE(fits(s3, schema, color_fits_form_not));
}

TEST(Category, FromObjectIsOnePointPerFeature) {
  const Schema schema = Schema::sortingScenario();
  const std::vector<double> values{0.8, 0, 0.05, 0.15, 0.9, 0.1};
  const Category category = Category::fromObject(7, schema, 3, values);
  EXPECT_EQ(category.id, 7u);
  EXPECT_EQ(category.objects, 1);
  ASSERT_EQ(category.features.size(), 2u);
  EXPECT_EQ(category.features[0].size(), 1u);
  EXPECT_EQ(category.experiences.size(), 3u);
  EXPECT_FALSE(category.firstPositiveAction());
  EXPECT_TRUE(fits(category, schema, values));
}

TEST(FindContainingVector, PrefersTheNarrowest) {
  std::vector<IntervalVector> vectors{{{{0, 1}, {0, 1}}, 1}, {{{0.4, 0.6}, {0.4, 0.6}}, 1}};
  const std::vector<double> inside_both{0.5, 0.5};
  const std::vector<double> inside_wide{0.9, 0.1};
  EXPECT_EQ(findContainingVector(vectors, inside_both), 1u);
  EXPECT_EQ(findContainingVector(vectors, inside_wide), 0u);
  const std::vector<double> outside{0.5, 1.5};
  EXPECT_FALSE(findContainingVector(vectors, outside));
}

}  // namespace
}  // namespace hybridcat::knowledge
