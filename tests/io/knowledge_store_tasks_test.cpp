// Several named tasks in one knowledge file: each its own learner and log, a new one started
// from another's categories, and nothing one task learns reaching another's knowledge.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "hybridcat/core/rng.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/knowledge/task_transfer.h"
#include "scratch_files.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return testing::scratchDirectory("hybridcat_tasks_test_", name);
}

// Sorting-like objects: a color and a shape, each mostly one characteristic.
std::vector<double> object(Rng& rng) {
  std::vector<double> values(6, 0.0);
  values[rng.uniformIndex(4)] = 0.7 + 0.3 * rng.uniform01();
  values[4 + rng.uniformIndex(2)] = 1.0;
  return values;
}

// `steps` steps recorded in `store`; `correct` gives the right action for an object.
void learn(KnowledgeStore& store,
           int steps,
           std::uint64_t seed,
           const std::function<ActionId(const std::vector<double>&)>& correct) {
  Learner learner = store.learner().value();
  Rng rng(seed);
  for (int i = 0; i < steps; ++i) {
    const std::vector<double> values = object(rng);
    const Decision d = learner.perceive(values).value();
    const double reward = d.action == correct(values) ? 1.0 : -1.0;
    ASSERT_TRUE(learner.reward(d, reward).ok());
    Episode episode;
    episode.source = "test";
    episode.features = values;
    episode.decision = d;
    episode.performed = d.action;
    episode.reward = reward;
    episode.request_id = "object-" + std::to_string(seed) + "-" + std::to_string(i);
    ASSERT_TRUE(store.recordStep(learner, episode).ok());
  }
}

ActionId byShape(const std::vector<double>& v) { return v[4] > 0 ? 1u : 0u; }
// Hand over the red things (action 0), leave the others (1).
ActionId redOrNot(const std::vector<double>& v) { return v[0] > 0 ? 0u : 1u; }

ActionSet handOver() { return ActionSet::create({"hand-over", "leave"}).value(); }

// A file whose task "sorting" learnt 40 objects.
std::string sortedFile(const fs::path& dir) {
  std::string path = (dir / "kb.db").string();
  const Learner fresh = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                        LearnerOptions::defaults(), 3)
                            .value();
  auto store = KnowledgeStore::create(path, fresh.state(), "sorting").value();
  learn(store, 40, 7, byShape);
  return path;
}

TEST(KnowledgeStoreTasks, ASecondTaskLearnsInTheSameFileWithoutChangingTheFirst) {
  const fs::path dir = scratch("two");
  const std::string path = sortedFile(dir);
  LearnerState sorting_after;
  {
    auto store = KnowledgeStore::open(path).value();
    EXPECT_EQ(store.task(), "sorting");
    sorting_after = store.currentState();
    const LearnerState start =
        transferredState(sorting_after, handOver(), TransferOptions{}, 9).value();
    ASSERT_TRUE(store.addTask("hand-over", start).ok());
    // The store goes on with its own task.
    EXPECT_EQ(store.task(), "sorting");
    EXPECT_EQ(store.currentState(), sorting_after);
  }
  {
    auto second = KnowledgeStore::open(path, StoreAccess::ReadWrite, {}, "hand-over").value();
    EXPECT_EQ(second.task(), "hand-over");
    EXPECT_EQ(second.episodeCount(), 0);
    EXPECT_EQ(second.currentState().actions, handOver());
    EXPECT_EQ(second.currentState().categories.size(), second.initialState().categories.size());
    learn(second, 25, 7, redOrNot);
    EXPECT_EQ(second.episodeCount(), 25);
  }
  auto first = KnowledgeStore::open(path, StoreAccess::ReadOnly).value();
  EXPECT_EQ(first.currentState(), sorting_after);
  EXPECT_EQ(first.episodeCount(), 40);
  auto second = KnowledgeStore::open(path, StoreAccess::ReadOnly, {}, "hand-over").value();
  // Each task's log, replayed from its initial state, gives its own current state.
  for (const KnowledgeStore* store : {&first, &second}) {
    Learner replayed = Learner::fromState(store->initialState()).value();
    ASSERT_TRUE(replayEpisodes(replayed, store->episodes().value()).ok());
    EXPECT_EQ(replayed.state(), store->currentState()) << store->task();
  }
  // The same request ids as the first task's (seed 7 in both): a request is one task's.
  EXPECT_EQ(second.episodeForRequest("object-7-3").value()->performed,
            second.episodes().value()[3].performed);
  EXPECT_EQ(first.episodeForRequest("object-7-3").value()->performed,
            first.episodes().value()[3].performed);
  const auto tasks = first.tasks().value();
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].name, "sorting");
  EXPECT_EQ(tasks[0].episodes, 40);
  EXPECT_EQ(tasks[0].actions, ActionSet::sortingScenario().names());
  EXPECT_EQ(tasks[1].name, "hand-over");
  EXPECT_EQ(tasks[1].episodes, 25);
  EXPECT_EQ(tasks[1].categories, second.currentState().categories.size());
  EXPECT_EQ(tasks[1].step, second.currentState().step);
  fs::remove_all(dir);
}

TEST(KnowledgeStoreTasks, UndoImportAndWideningChangeOnlyTheirTask) {
  const fs::path dir = scratch("own");
  const std::string path = sortedFile(dir);
  LearnerState sorting;
  {
    auto first = KnowledgeStore::open(path).value();
    sorting = first.currentState();
    const LearnerState start = transferredState(sorting, handOver(), TransferOptions{}, 2).value();
    ASSERT_TRUE(first.addTask("hand-over", start).ok());
  }
  const Schema wider = Schema::create({{"color", {"red", "green", "yellow", "brown", "blue"}},
                                       {"shape", {"circular", "rectangular"}}})
                           .value();
  {
    auto second = KnowledgeStore::open(path, StoreAccess::ReadWrite, {}, "hand-over").value();
    learn(second, 12, 5, redOrNot);
    const LearnerState learnt = second.currentState();
    ASSERT_TRUE(second.undoLast().ok());
    EXPECT_NE(second.currentState(), learnt);
    ASSERT_TRUE(second.replaceState(learnt).ok());
    ASSERT_TRUE(second.widenSchema(wider).ok());
    EXPECT_EQ(second.currentState().schema, wider);
  }
  auto first = KnowledgeStore::open(path, StoreAccess::ReadOnly).value();
  EXPECT_EQ(first.currentState(), sorting);
  EXPECT_EQ(first.initialState().schema, Schema::sortingScenario());
  EXPECT_EQ(first.episodeCount(), 40);
  const std::vector<Episode> sorted = first.episodes().value();
  for (const Episode& e : sorted) EXPECT_EQ(e.features.size(), 6u);
  auto second = KnowledgeStore::open(path, StoreAccess::ReadOnly, {}, "hand-over").value();
  EXPECT_EQ(second.currentState().schema, wider);
  EXPECT_EQ(second.initialState().schema, wider);
  EXPECT_EQ(second.episodeCount(), 11);
  EXPECT_EQ(second.baseEpisode(), second.episodes().value().back().id);
  fs::remove_all(dir);
}

// Each task has its writer: two sessions on two tasks of one file learn side by side, while a
// second writer of the same task is refused as before.
TEST(KnowledgeStoreTasks, TwoTasksOfOneFileAreWrittenSideBySide) {
  const fs::path dir = scratch("side_by_side");
  const std::string path = sortedFile(dir);
  auto first = KnowledgeStore::open(path).value();
  ASSERT_TRUE(
      first.addTask("hand-over", transferredState(first.currentState(), handOver(), {}, 4).value())
          .ok());
  auto second = KnowledgeStore::open(path, StoreAccess::ReadWrite, {}, "hand-over");
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_TRUE(fs::exists(path + "-writer-hand-over"));
  for (const std::string task : {"", "sorting", "hand-over"}) {
    auto again = KnowledgeStore::open(path, StoreAccess::ReadWrite, {}, task);
    ASSERT_FALSE(again.ok()) << task;
    EXPECT_NE(again.error().message.find("in use by process"), std::string::npos)
        << again.error().message;
  }
  // Steps of both, in turn, each in its own transactions.
  for (std::uint64_t round = 0; round < 3; ++round) {
    learn(first, 4, 20 + round, byShape);
    learn(*second, 4, 30 + round, redOrNot);
  }
  const LearnerState sorting = first.currentState(), hand_over = second->currentState();
  EXPECT_EQ(first.episodeCount(), 52);
  EXPECT_EQ(second->episodeCount(), 12);
  first = KnowledgeStore::open(path, StoreAccess::ReadOnly).value();
  second = KnowledgeStore::open(path, StoreAccess::ReadOnly, {}, "hand-over");
  EXPECT_FALSE(fs::exists(path + "-writer"));
  EXPECT_FALSE(fs::exists(path + "-writer-hand-over"));
  EXPECT_EQ(first.currentState(), sorting);
  EXPECT_EQ(second->currentState(), hand_over);
  Learner replayed = Learner::fromState(second->initialState()).value();
  ASSERT_TRUE(replayEpisodes(replayed, second->episodes().value()).ok());
  EXPECT_EQ(replayed.state(), hand_over);
  fs::remove_all(dir);
}

TEST(KnowledgeStoreTasks, AnUnknownTaskOrABadNameIsRefusedNamingTheTasks) {
  const fs::path dir = scratch("refused");
  const std::string path = sortedFile(dir);
  auto missing = KnowledgeStore::open(path, StoreAccess::ReadOnly, {}, "hand-over");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::InvalidArgument);
  EXPECT_NE(missing.error().message.find("no task 'hand-over' (its tasks: sorting)"),
            std::string::npos)
      << missing.error().message;
  auto store = KnowledgeStore::open(path).value();
  const LearnerState state = store.currentState();
  const LearnerState start = transferredState(state, handOver(), TransferOptions{}, 1).value();
  for (const std::string bad : {"", "hand over", "a,b", "sorting"}) {
    auto added = store.addTask(bad, start);
    ASSERT_FALSE(added.ok()) << bad;
    EXPECT_EQ(added.error().code, ErrorCode::InvalidArgument) << bad;
  }
  EXPECT_EQ(store.tasks().value().size(), 1u);
  EXPECT_EQ(store.currentState(), state);
  auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly).value();
  EXPECT_FALSE(reader.addTask("hand-over", start).ok());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hybridcat::io
