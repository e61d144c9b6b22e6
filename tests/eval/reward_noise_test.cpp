#include "hybridcat/eval/reward_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "hybridcat/eval/baselines/linucb.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/stream_run.h"

namespace hybridcat::eval {
namespace {

using sorting::SortingType;

ObjectStream repeated(SortingType type, std::size_t count) {
  ObjectStream stream{Schema::sortingScenario(), ActionSet::sortingScenario(), {}};
  for (std::size_t i = 0; i < count; ++i) {
    stream.items.push_back({sorting::exactFeatures(type), std::string(sorting::toString(type)),
                            sorting::correctAction(type)});
  }
  return stream;
}

TEST(FlippedRewards, FlipTheirShareOfStepsTheSameForOneSeed) {
  EXPECT_EQ(flippedRewards(50, 0.0, 7), std::vector<char>(50, 0));
  EXPECT_EQ(flippedRewards(50, 1.0, 7), std::vector<char>(50, 1));
  const auto flags = flippedRewards(100'000, 0.1, 7);
  const double share = std::accumulate(flags.begin(), flags.end(), 0.0) / 100'000.0;
  EXPECT_NEAR(share, 0.1, 0.005);
  EXPECT_EQ(flags, flippedRewards(100'000, 0.1, 7));
  EXPECT_NE(flags, flippedRewards(100'000, 0.1, 8));
}

TEST(FlippedRewards, ARateOutsideZeroToOneIsRefusedNamingIt) {
  EXPECT_FALSE(checkFlipRate(0.0, "--flip-rewards"));
  EXPECT_FALSE(checkFlipRate(1.0, "--flip-rewards"));
  for (double rate : {-0.1, 1.5, std::nan("")}) {
    const auto error = checkFlipRate(rate, "--flip-rewards");
    ASSERT_TRUE(error) << rate;
    EXPECT_NE(error->message.find("--flip-rewards"), std::string::npos) << error->message;
  }
}

// A supervisor who flips every reward praises the wrong actions: the learner settles on one of
// them, and every step after the first few is wrong against the true map.
TEST(FlippedRewards, TheLearnerHearsTheFlippedRewardAndIsScoredAgainstTheTrueMap) {
  const ObjectStream stream = repeated(SortingType::RedApple, 30);
  const auto honest = runStream(stream, knowledge::LearnerOptions::defaults(), 1).value();
  EXPECT_LE(honest.measures.wrong_actions, 2u);
  const std::vector<char> every(30, 1);
  const auto fooled = runStream(stream, knowledge::LearnerOptions::defaults(), 1, every).value();
  EXPECT_GE(fooled.measures.wrong_actions, 28u);
  for (const StepRecord& step : fooled.steps) EXPECT_TRUE(step.reward_flipped);
  EXPECT_FALSE(honest.steps.front().reward_flipped);

  const std::vector<char> too_few(29, 0);
  const auto refused = runStream(stream, knowledge::LearnerOptions::defaults(), 1, too_few);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("29 reward flags for 30 objects"), std::string::npos);
}

TEST(FlippedRewards, TheBaselineHearsTheSameSupervisorAsTheLearner) {
  sorting::SortExperimentOptions options;
  options.reward_flip_rate = 0.2;
  options.seed = 5;
  Rng order_rng = sorting::orderRng(options.seed, 0);
  const ObjectStream multiset = sorting::drawMultiset(options, 0).value();
  const ObjectStream order = sorting::shuffled(multiset, order_rng);
  const std::uint64_t seed = sorting::learnerSeed(options.seed, 0);
  const RunRecord run = sorting::runOrder(order, options, seed).value();

  const auto flags = flippedRewards(order.items.size(), 0.2, sorting::flipSeed(seed));
  ASSERT_EQ(run.steps.size(), flags.size());
  for (std::size_t i = 0; i < flags.size(); ++i) {
    EXPECT_EQ(run.steps[i].reward_flipped, flags[i] != 0) << "step " << i + 1;
  }
  ASSERT_TRUE(run.baseline);
  const auto baseline = baselines::runLinUcb(order, *options.baseline, seed, nullptr, flags);
  EXPECT_EQ(run.baseline->wrong_actions, baseline.value().wrong_actions);
  const auto unflipped = baselines::runLinUcb(order, *options.baseline, seed);
  EXPECT_NE(run.baseline->wrong_actions, unflipped.value().wrong_actions);

  options.reward_flip_rate = 2.0;
  EXPECT_FALSE(sorting::runOrder(order, options, seed));
}

}  // namespace
}  // namespace hybridcat::eval
