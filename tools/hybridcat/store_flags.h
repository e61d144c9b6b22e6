#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/session/session.h"
#include "learner_flags.h"

namespace CLI {
class App;
}

namespace hybridcat::cli {

/// What a command that opens a knowledge store, or creates it when missing, is told: the task
/// of the file to work on, and of a new one its features and actions, its learner's seed and
/// options.
struct StoreFlags {
  /// The file's task (empty: not given). A new file's task is named so, and without a stream
  /// it must be a built-in task (sorting, wcst), which gives its features and actions.
  std::string task;
  std::uint64_t seed = 1;
  LearnerFlags learner;
  /// Seconds to wait for another writer of an existing store to let it go (0: refuse at once).
  double wait_seconds = 0.0;
  std::chrono::milliseconds wait() const {
    return std::chrono::milliseconds(static_cast<std::int64_t>(wait_seconds * 1000.0));
  }

  /// The new store's start; a CSV stream, when given, defines the features and actions.
  Result<session::NewStore> newStore(const std::optional<ObjectStream>& stream) const;

  /// The task of the existing file `path` to open: the one --task names, or its first. A file
  /// of one task that --task does not name is still opened on it when --task is the built-in
  /// task whose actions it has (a file made before files held several tasks, or a script that
  /// names the built-in task of its store). Empty when the file does not exist or --task was
  /// not given.
  Result<std::string> existingTask(const std::string& path) const;
};

/// On standard error, which task of `store`'s file is worked on, where the file holds several.
void reportTask(const io::KnowledgeStore& store);

/// --task, --seed, --config, --set and --wait.
void addStoreFlags(CLI::App& command, StoreFlags& flags);

}  // namespace hybridcat::cli
