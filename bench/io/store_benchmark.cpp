// One supervisor session step on a knowledge store of N categories: the learner decides and
// learns, and the store commits the step (the categories that changed, the counters, the
// weights and the episode) in one synchronous SQLite transaction. Beside it, in the same run,
// what encoding the whole state as one JSON text costs, which a store that wrote the state
// whole would pay on every step.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "../knowledge/benchmark_graph.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/knowledge_store.h"

namespace {

using namespace hybridcat;
using namespace hybridcat::knowledge;

void BM_SessionStep(benchmark::State& state) {
  const auto categories = static_cast<std::size_t>(state.range(0));
  // In the working directory, on the disk a user's store would be on.
  const std::filesystem::path dir =
      std::filesystem::current_path() / ("store_benchmark_" + std::to_string(categories));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Learner learner = hybridcat::bench::benchmarkLearner(LearnerOptions::defaults());
  // The store grows with the learner, as in a session: a store created from a learner of
  // 10,000 categories would check that state by building a second such learner.
  auto store = io::KnowledgeStore::create((dir / "kb.db").string(), learner.state()).value();
  std::vector<std::vector<double>> objects;
  hybridcat::bench::growTo(learner, categories, objects, [&](const Decision& decision) {
    io::Episode episode;
    episode.source = "building";
    episode.features = objects.back();
    episode.decision = decision;
    episode.performed = decision.action;
    episode.reward = 1.0;
    if (!store.recordStep(learner, episode)) state.SkipWithError("the graph was not stored");
  });
  std::size_t next = 0;
  double commit_seconds = 0.0;
  for (auto _ : state) {
    io::Episode episode;
    episode.source = "benchmark";
    episode.features = objects[next];
    episode.decision = learner.perceive(objects[next]).value();
    episode.performed = episode.decision.action;
    episode.reward = 1.0;
    (void)learner.reward(episode.decision, episode.reward).value();
    const auto start = std::chrono::steady_clock::now();
    if (!store.recordStep(learner, episode)) state.SkipWithError("the step was not stored");
    commit_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    next = (next + 1) % objects.size();
  }
  state.counters["categories"] = static_cast<double>(learner.categoryCount());
  state.counters["commit_us"] =
      benchmark::Counter(commit_seconds * 1e6 / static_cast<double>(state.iterations()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionStep)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(3000)
    ->ArgName("categories")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
// As learner_benchmark: building 10,000 categories takes minutes (docs/results.md, "Speed").
BENCHMARK(BM_SessionStep)
    ->Arg(10000)
    ->ArgName("categories")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Iterations(200);

void BM_WholeStateAsJson(benchmark::State& state) {
  const auto categories = static_cast<std::size_t>(state.range(0));
  std::vector<std::vector<double>> objects;
  const Learner learner =
      hybridcat::bench::learnerWithCategories(categories, LearnerOptions::defaults(), objects);
  for (auto _ : state) benchmark::DoNotOptimize(io::knowledgeToJson(learner.state()).dump());
  state.counters["categories"] = static_cast<double>(learner.categoryCount());
}
BENCHMARK(BM_WholeStateAsJson)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->ArgName("categories")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeStateAsJson)
    ->Arg(10000)
    ->ArgName("categories")
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(20);

}  // namespace
