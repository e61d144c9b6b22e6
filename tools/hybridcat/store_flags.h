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

/// What a command that opens a knowledge store, or creates it when missing, is told about a new
/// one: its task (features and actions), its learner's seed and options.
struct StoreFlags {
  std::string task = "sorting";
  std::uint64_t seed = 1;
  LearnerFlags learner;
  /// Seconds to wait for another writer of an existing store to let it go (0: refuse at once).
  double wait_seconds = 0.0;
  std::chrono::milliseconds wait() const {
    return std::chrono::milliseconds(static_cast<std::int64_t>(wait_seconds * 1000.0));
  }

  /// The new store's start; a CSV stream, when given, defines the features and actions.
  Result<session::NewStore> newStore(const std::optional<ObjectStream>& stream) const;
};

/// --task, --seed, --config, --set and --wait.
void addStoreFlags(CLI::App& command, StoreFlags& flags);

}  // namespace hybridcat::cli
