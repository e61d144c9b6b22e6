// Learner steps per second on whole sorting runs (100 objects, a fresh learner each run), per
// variant and configuration: the cost a sweep pays per step, measurement included.

#include <benchmark/benchmark.h>

#include <limits>

#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/stream_run.h"

namespace {

using namespace hybridcat;

void BM_SortRun(benchmark::State& state) {
  eval::sorting::SortingScenarioOptions scenario;
  scenario.variant = state.range(0) == 0 ? eval::sorting::SortingVariant::Exact
                                         : eval::sorting::SortingVariant::Uncertain;
  const auto options = state.range(1) == 0 ? knowledge::LearnerOptions::defaults()
                                           : knowledge::LearnerOptions::reference();
  Rng rng(1);
  const auto multiset = eval::sorting::makeSortingMultiset(scenario, rng).value();
  std::uint64_t run = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    Rng order(Rng::derive(1, run));
    const auto stream = eval::sorting::shuffled(multiset, order);
    auto record = eval::runStream(stream, options, Rng::derive(2, run++)).value();
    steps += static_cast<std::int64_t>(record.steps.size());
    benchmark::DoNotOptimize(record);
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(std::string(eval::sorting::toString(scenario.variant)) +
                 (state.range(1) == 0 ? " default" : " reference"));
}
BENCHMARK(BM_SortRun)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"uncertain", "reference"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
