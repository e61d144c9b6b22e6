// One steady-state learning step (perceive + reward of an object that fits a known category
// and gets the reward its category already has) on a graph of N categories, in a world where
// the weights stay and in one where they move at every step.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "benchmark_graph.h"

namespace {

using namespace hybridcat;
using namespace hybridcat::knowledge;

// world 0: the default options (a known object rewarded as before moves nothing);
// world 1: the default with weight_evidence = every-witness, so that the categories that tried
// the action move the weights at every reward; world 2: the relearning preset, which does that
// with delta_aw = 0.3; world 3: relearning with merge_check = all-pairs, which checks every
// pair after every weight change (docs/algorithm.md, D39); world 4: the default without decay
// (decay = off), beside world 0 what asking every category whether it faded costs (D52); world
// 5: the default keeping only the rewards' signs (reward_values = sign), beside world 0 what
// keeping the estimates of D53 costs.
LearnerOptions worldOptions(std::int64_t world) {
  if (world == 4 || world == 5) {
    LearnerOptions options = LearnerOptions::defaults();
    if (world == 4) options.decay = Decay::Off;
    if (world == 5) options.reward_values = RewardValues::Sign;
    return options;
  }
  if (world >= 2) {
    LearnerOptions options = LearnerOptions::relearning();
    if (world == 3) options.merge_check = MergeCheck::AllPairs;
    return options;
  }
  LearnerOptions options = LearnerOptions::defaults();
  if (world == 1) options.weight_evidence = WeightEvidence::EveryWitness;
  return options;
}

const char* worldName(std::int64_t world) {
  static const char* const kNames[] = {"default",
                                       "default, weights moving",
                                       "relearning",
                                       "relearning, all pairs",
                                       "default, decay off",
                                       "default, signs only"};
  return kNames[world];
}

void BM_SteadyStateStep(benchmark::State& state) {
  const auto categories = static_cast<std::size_t>(state.range(0));
  // Every object is its own category (theta_mc = 1), so the graph keeps its size.
  std::vector<std::vector<double>> objects;
  Learner learner =
      hybridcat::bench::learnerWithCategories(categories, worldOptions(state.range(1)), objects);
  std::size_t next = 0;
  std::int64_t moved = 0;
  std::vector<double> before;
  for (auto _ : state) {
    before.assign(learner.weights().begin(), learner.weights().end());
    const Decision decision = learner.perceive(objects[next]).value();
    benchmark::DoNotOptimize(learner.reward(decision, Reward::Positive).value());
    moved += std::equal(before.begin(), before.end(), learner.weights().begin()) ? 0 : 1;
    next = (next + 1) % objects.size();
  }
  state.counters["categories"] = static_cast<double>(learner.categoryCount());
  // The share of steps whose reward moved the weights.
  state.counters["weights_moved"] =
      static_cast<double>(moved) /
      static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  state.counters["resident_MiB"] = hybridcat::bench::residentMiB();
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(worldName(state.range(1)));
}
BENCHMARK(BM_SteadyStateStep)
    ->ArgsProduct({{10, 100, 1000, 10000}, {0, 1, 2, 4, 5}})
    ->ArgNames({"categories", "world"})
    ->Unit(benchmark::kMicrosecond);
// Checking every pair grows with their square: 10,000 categories would take seconds a step.
BENCHMARK(BM_SteadyStateStep)
    ->ArgsProduct({{10, 100, 1000}, {3}})
    ->ArgNames({"categories", "world"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
