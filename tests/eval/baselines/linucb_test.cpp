#include "hybridcat/eval/baselines/linucb.h"

#include <gtest/gtest.h>

#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval::baselines {
namespace {

ObjectStream twoKinds(std::size_t objects) {
  // Feature a decides: [1, 0] wants action 0, [0, 1] action 1.
  ObjectStream stream{Schema::create({{"a", {"x", "y"}}}).value(),
                      ActionSet::create({"left", "right"}).value(),
                      {}};
  for (std::size_t i = 0; i < objects; ++i) {
    const bool x = i % 2 == 0;
    stream.items.push_back({{x ? 1.0 : 0.0, x ? 0.0 : 1.0}, x ? "x" : "y", x ? 0u : 1u});
  }
  return stream;
}

TEST(LinUcb, LearnsASeparableTaskAndStopsErring) {
  std::vector<char> wrong;
  const auto run = runLinUcb(twoKinds(200), LinUcbOptions{}, 1, &wrong).value();
  EXPECT_EQ(run.steps, 200u);
  ASSERT_EQ(wrong.size(), 200u);
  EXPECT_LE(run.wrong_actions, 4u);
  EXPECT_LT(run.last_wrong_step, 20u);
}

TEST(LinUcb, APositiveRewardRaisesOnlyThatActionsEstimate) {
  LinUcb bandit(2, 2, LinUcbOptions{0.0, 1.0}, 3);
  const std::vector<double> x{1.0, 0.0};
  bandit.update(x, 1, 1.0);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(bandit.choose(x), 1u);
  bandit.update(x, 1, -1.0);
  bandit.update(x, 1, -1.0);
  EXPECT_EQ(bandit.choose(x), 0u);  // mean of action 1 is now below 0, action 0's is 0
}

TEST(LinUcb, TiesAreBrokenAtRandom) {
  std::set<ActionId> chosen;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    LinUcb bandit(2, 3, LinUcbOptions{}, seed);
    chosen.insert(bandit.choose(std::vector<double>{0.5, 0.5}));
  }
  EXPECT_EQ(chosen.size(), 3u);
}

TEST(LinUcb, CannotLearnAConjunctionThatNoWeightedSumSeparates) {
  // XOR of two one-hot features: a linear model per action never gets it right for good.
  ObjectStream stream{Schema::create({{"a", {"p", "q"}}, {"b", {"r", "s"}}}).value(),
                      ActionSet::create({"left", "right"}).value(),
                      {}};
  for (std::size_t i = 0; i < 400; ++i) {
    const bool p = i % 2 == 0, r = (i / 2) % 2 == 0;
    stream.items.push_back(
        {{p ? 1.0 : 0.0, p ? 0.0 : 1.0, r ? 1.0 : 0.0, r ? 0.0 : 1.0}, "", p == r ? 0u : 1u});
  }
  const auto run = runLinUcb(stream, LinUcbOptions{}, 1).value();
  EXPECT_GT(run.wrong_actions, 100u);
  EXPECT_GT(run.last_wrong_step, 300u);
}

TEST(LinUcb, RejectsBadOptionsAndObjects) {
  EXPECT_FALSE(runLinUcb(twoKinds(2), LinUcbOptions{-1.0, 1.0}, 1));
  EXPECT_FALSE(runLinUcb(twoKinds(2), LinUcbOptions{0.25, 0.0}, 1));
  auto stream = twoKinds(3);
  stream.items[2].values.push_back(0.0);
  const auto bad = runLinUcb(stream, LinUcbOptions{}, 1);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("object 3"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::eval::baselines
