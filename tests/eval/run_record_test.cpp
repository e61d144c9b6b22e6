#include "hybridcat/eval/run_record.h"

#include <gtest/gtest.h>

namespace hybridcat::eval {
namespace {

std::vector<StepRecord> steps(const std::vector<bool>& desired, const std::vector<bool>& wrong) {
  std::vector<StepRecord> out;
  for (std::size_t i = 0; i < desired.size(); ++i) {
    StepRecord s;
    s.step = i + 1;
    s.desired = desired[i];
    s.wrong = wrong[i];
    out.push_back(s);
  }
  return out;
}

TEST(ComputeMeasures, DesiredFromTheLastBreakToTheEnd) {
  // classes: A A B C ...; desired broken at step 5, holds from 6 on.
  const auto records = steps({1, 1, 1, 1, 0, 1, 1, 1}, {1, 0, 1, 0, 1, 0, 0, 0});
  const auto m = computeMeasures(records, {0, 0, 1, 2, 2, 0, 1, 2});
  EXPECT_EQ(m.lower_bound, 4u);
  ASSERT_TRUE(m.steps_to_desired);
  EXPECT_EQ(*m.steps_to_desired, 6u);
  EXPECT_TRUE(m.reached);
  EXPECT_EQ(m.wrong_actions, 3u);
  EXPECT_EQ(m.last_wrong_step, 5u);
  EXPECT_EQ(m.steps, 8u);
}

TEST(ComputeMeasures, NeverBelowTheLowerBound) {
  const auto records = steps({1, 1, 1, 1, 1}, {0, 0, 0, 0, 0});
  const auto m = computeMeasures(records, {0, 0, 0, 1, 1});
  EXPECT_EQ(m.lower_bound, 4u);
  EXPECT_EQ(m.steps_to_desired, 4u);
  EXPECT_EQ(m.last_wrong_step, 0u);
}

TEST(ComputeMeasures, NotReachedWhenTheRunEndsWrong) {
  const auto records = steps({1, 1, 1, 0}, {0, 0, 0, 1});
  const auto m = computeMeasures(records, {0, 1, 0, 1});
  EXPECT_FALSE(m.reached);
  EXPECT_FALSE(m.steps_to_desired);
  EXPECT_EQ(m.lower_bound, 2u);
}

}  // namespace
}  // namespace hybridcat::eval
