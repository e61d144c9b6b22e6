#include "store_flags.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <tuple>

#include "cli_support.h"
#include "hybridcat/eval/builtin_tasks.h"
#include "hybridcat/io/knowledge_store.h"

namespace hybridcat::cli {

Result<session::NewStore> StoreFlags::newStore(const std::optional<ObjectStream>& stream) const {
  auto options = learner.resolve();
  if (!options) return options.error();
  session::NewStore start;
  start.options = *options;
  start.seed = seed;
  start.task = !task.empty() ? task : stream ? io::kFirstTask : "sorting";
  if (stream) {
    start.schema = stream->schema;
    start.actions = stream->actions;
  } else {
    auto builtin = eval::builtinTask(start.task);
    if (!builtin) return builtin.error();
    std::tie(start.schema, start.actions) = *builtin;
  }
  return start;
}

Result<std::string> StoreFlags::existingTask(const std::string& path) const {
  std::error_code missing;
  if (task.empty() || !std::filesystem::exists(path, missing)) return std::string();
  auto store = io::KnowledgeStore::open(path, io::StoreAccess::ReadOnly);
  if (!store) return store.error();
  auto tasks = store->tasks();
  if (!tasks) return tasks.error();
  for (const io::TaskSummary& held : *tasks) {
    if (held.name == task) return task;
  }
  auto builtin = eval::builtinTask(task);
  if (tasks->size() == 1 && builtin && builtin->second == store->initialState().actions) {
    return store->task();
  }
  // Opening it names the tasks the file holds.
  auto named = io::KnowledgeStore::open(path, io::StoreAccess::ReadOnly, {}, task);
  if (!named) return Error{named.error().code, "--task: " + named.error().message};
  return task;
}

void reportTask(const io::KnowledgeStore& store) {
  auto tasks = store.tasks();
  if (!tasks || tasks->size() < 2) return;
  std::cerr << store.path() << ": task " << store.task() << " (of " << tasks->size()
            << "; --task chooses)\n";
}

void addStoreFlags(CLI::App& command, StoreFlags& flags) {
  command.add_option("--task", flags.task,
                     "the task of the knowledge file to work on (default: its first); a new "
                     "file's task, whose features and actions are built in: sorting (the "
                     "default) or wcst (a --stream defines its own)");
  command.add_option("--seed", flags.seed, "seed of a new store's learner")
      ->check(within64Bits())
      ->capture_default_str();
  addLearnerFlags(command, flags.learner);
  command
      .add_option("--wait", flags.wait_seconds,
                  "seconds to wait for another session or server writing to the store to stop "
                  "(0: refuse at once, naming it)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
}

}  // namespace hybridcat::cli
