// A learning step that changes no structure allocates no memory. Counted by replacing the
// global operator new for this test binary; only counted while a test enables it.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// These definitions pair malloc with free on purpose; GCC cannot see that they replace the
// standard pair together.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace hybridcat::knowledge {
namespace {

using namespace testing;

TEST(LearnerAllocation, SteadyStateStepAllocatesNothing) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 11)
                        .value();
  const std::vector<SortingObject> objects{kRedApple, kGreenApple, kBrownApple,
                                           kRedBlock, kGreenBlock, kYellowBlock};
  const ActionId correct[6] = {kFruitBasket, kFruitBasket, kRubbishBin, kToyBox, kToyBox, kToyBox};
  // Learn until every type is sorted correctly from its own experience.
  for (int round = 0; round < 30; ++round) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Decision d = learner.perceive(objects[i]).value();
      ASSERT_TRUE(
          learner.reward(d, d.action == correct[i] ? Reward::Positive : Reward::Negative).ok());
    }
  }
  g_allocations = 0;
  g_counting = true;
  int steady_steps = 0;
  for (int round = 0; round < 20; ++round) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      auto d = learner.perceive(objects[i]);
      if (!d.ok() || d->rule != SelectionRule::OwnExperience) break;
      auto r = learner.reward(*d, Reward::Positive);
      if (!r.ok()) break;
      ++steady_steps;
    }
  }
  g_counting = false;
  EXPECT_EQ(steady_steps, 120);  // every counted step was a steady-state one
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace hybridcat::knowledge
