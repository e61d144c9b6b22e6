#include "hybridcat/knowledge/similarity.h"

#include <gtest/gtest.h>

#include <vector>

namespace hybridcat::knowledge {
namespace {

using E = Experience;

IntervalVector point(std::vector<double> values, std::int64_t count) {
  auto vector = IntervalVector::point(values);
  vector.count = count;
  return vector;
}

TEST(FeatureSimilarity, IdenticalPointsAreOne) {
  const std::vector<IntervalVector> a{point({1, 0, 0, 0}, 1)};
  EXPECT_DOUBLE_EQ(featureSimilarity(a, 1, a, 1), 1.0);
}

TEST(FeatureSimilarity, OppositeOneHotsAreMinusOne) {
  const std::vector<IntervalVector> red{point({1, 0, 0, 0}, 1)};
  const std::vector<IntervalVector> green{point({0, 1, 0, 0}, 1)};
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, green, 1), -1.0);
}

TEST(FeatureSimilarity, SumsOverTheSmallerSetWithProbabilities) {
  // C_j = {green} (P 1); C_k = {red, green, yellow} (P 1/3 each): the best partner of green is
  // green with (1 - 0) * 1 * 1/3.
  const std::vector<IntervalVector> green{point({0, 1, 0, 0}, 1)};
  const std::vector<IntervalVector> blocks{point({1, 0, 0, 0}, 1), point({0, 1, 0, 0}, 1),
                                           point({0, 0, 1, 0}, 1)};
  EXPECT_DOUBLE_EQ(featureSimilarity(green, 1, blocks, 3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(featureSimilarity(blocks, 3, green, 1), 1.0 / 3.0);
}

TEST(FeatureSimilarity, EqualSizedSetsAreSymmetric) {
  const std::vector<IntervalVector> a{point({1, 0}, 3), point({0.5, 0.5}, 1)};
  const std::vector<IntervalVector> b{point({0.9, 0.1}, 1), point({0.2, 0.8}, 1)};
  EXPECT_DOUBLE_EQ(featureSimilarity(a, 4, b, 2), featureSimilarity(b, 2, a, 4));
}

TEST(ExperienceSimilarity, SharedPositiveAgreesAndConflictDisagrees) {
  const std::vector<E> a{E::Positive, E::Negative, E::None};
  const std::vector<E> b{E::Positive, E::Positive, E::None};
  EXPECT_DOUBLE_EQ(experienceSimilarity(a, b, SharedNegative::Agreement, DistinctPositives::Ignore),
                   0.0);
  const std::vector<E> c{E::Positive, E::None, E::None};
  EXPECT_DOUBLE_EQ(experienceSimilarity(a, c, SharedNegative::Agreement, DistinctPositives::Ignore),
                   1.0);
}

TEST(ExperienceSimilarity, SharedNegativeReadings) {
  const std::vector<E> a{E::None, E::None, E::Negative};
  const std::vector<E> b{E::None, E::None, E::Negative};
  EXPECT_DOUBLE_EQ(experienceSimilarity(a, b, SharedNegative::Agreement, DistinctPositives::Ignore),
                   1.0);
  EXPECT_DOUBLE_EQ(
      experienceSimilarity(a, b, SharedNegative::NoEvidence, DistinctPositives::Ignore), 0.0);
}

TEST(ExperienceSimilarity, DistinctPositivesReadings) {
  const std::vector<E> apple{E::None, E::Positive, E::None};
  const std::vector<E> block{E::Positive, E::None, E::None};
  EXPECT_DOUBLE_EQ(
      experienceSimilarity(apple, block, SharedNegative::Agreement, DistinctPositives::Ignore),
      0.0);
  EXPECT_DOUBLE_EQ(experienceSimilarity(apple, block, SharedNegative::Agreement,
                                        DistinctPositives::Disagreement),
                   -1.0);
  // A category with no positive at all gives no such evidence.
  const std::vector<E> failed{E::Negative, E::None, E::None};
  EXPECT_DOUBLE_EQ(experienceSimilarity(apple, failed, SharedNegative::NoEvidence,
                                        DistinctPositives::Disagreement),
                   0.0);
}

TEST(ExperienceSimilarity, NeutralCountsAsZeroEvidence) {
  const std::vector<E> a{E::Positive, E::Neutral};
  const std::vector<E> b{E::Positive, E::Negative};
  EXPECT_DOUBLE_EQ(experienceSimilarity(a, b, SharedNegative::Agreement, DistinctPositives::Ignore),
                   0.5);
}

}  // namespace
}  // namespace hybridcat::knowledge
