// One steady-state learning step (perceive + reward of an object that fits a known category
// and gets the reward its category already has) on a graph of N categories.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <fstream>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"

namespace {

using namespace hybridcat;
using namespace hybridcat::knowledge;

// Three features of four characteristics (like the card sorting test), uncertain values.
Schema benchmarkSchema() {
  return Schema::create({{"a", {"p", "q", "r", "s"}},
                         {"b", {"p", "q", "r", "s"}},
                         {"c", {"p", "q", "r", "s"}}})
      .value();
}

std::vector<double> randomObject(Rng& rng) {
  std::vector<double> values(12);
  for (std::size_t f = 0; f < 3; ++f) {
    double sum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) sum += values[4 * f + i] = rng.uniform01();
    for (std::size_t i = 0; i < 4; ++i) values[4 * f + i] /= sum;
  }
  return values;
}

// The process's resident memory in MiB, from /proc (0 where it cannot be read).
double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

void BM_SteadyStateStep(benchmark::State& state) {
  const auto categories = static_cast<std::size_t>(state.range(0));
  const bool relearning = state.range(1) != 0;
  // Both keep every object its own category (theta_mc = 1); relearning also lets every
  // category that tried the action move the weights, which makes the merge check look at
  // every pair again.
  LearnerOptions options = relearning ? LearnerOptions::relearning() : LearnerOptions::defaults();
  options.theta_mc = 1.0;
  Learner learner = Learner::create(benchmarkSchema(),
                                    ActionSet::create({"w", "x", "y", "z"}).value(), options, 1)
                        .value();
  Rng rng(2);
  std::vector<std::vector<double>> objects;
  while (learner.categoryCount() < categories) {
    objects.push_back(randomObject(rng));
    const Decision decision = learner.perceive(objects.back()).value();
    (void)learner.reward(decision, Reward::Positive).value();
  }
  std::size_t next = 0;
  for (auto _ : state) {
    const Decision decision = learner.perceive(objects[next]).value();
    benchmark::DoNotOptimize(learner.reward(decision, Reward::Positive).value());
    next = (next + 1) % objects.size();
  }
  state.counters["categories"] = static_cast<double>(learner.categoryCount());
  state.counters["resident_MiB"] = residentMiB();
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
