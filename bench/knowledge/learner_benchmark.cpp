// One steady-state learning step (perceive + reward of an object that fits a known category
// and gets the reward its category already has) on a graph of N categories.

#include <benchmark/benchmark.h>

#include <vector>

#include "benchmark_graph.h"

namespace {

using namespace hybridcat;
using namespace hybridcat::knowledge;

void BM_SteadyStateStep(benchmark::State& state) {
  const auto categories = static_cast<std::size_t>(state.range(0));
  const bool relearning = state.range(1) != 0;
  // Both keep every object its own category (theta_mc = 1); relearning also lets every
  // category that tried the action move the weights, which makes the merge check look at
  // every pair again.
  std::vector<std::vector<double>> objects;
  Learner learner = hybridcat::bench::learnerWithCategories(
      categories, relearning ? LearnerOptions::relearning() : LearnerOptions::defaults(), objects);
  std::size_t next = 0;
  for (auto _ : state) {
    const Decision decision = learner.perceive(objects[next]).value();
    benchmark::DoNotOptimize(learner.reward(decision, Reward::Positive).value());
    next = (next + 1) % objects.size();
  }
  state.counters["categories"] = static_cast<double>(learner.categoryCount());
  state.counters["resident_MiB"] = hybridcat::bench::residentMiB();
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(relearning ? "relearning" : "default");
}
BENCHMARK(BM_SteadyStateStep)
    ->ArgsProduct({{10, 100, 1000}, {0, 1}})
    ->ArgNames({"categories", "relearning"})
    ->Unit(benchmark::kMicrosecond);
// 10,000 categories with the default only: building them under relearning rechecks every pair
// after each of the 10,000 rewards (docs/results.md, "Speed").
BENCHMARK(BM_SteadyStateStep)
    ->Args({10000, 0})
    ->ArgNames({"categories", "relearning"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
