#pragma once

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

  /// The new store's start; a CSV stream, when given, defines the features and actions.
  Result<session::NewStore> newStore(const std::optional<ObjectStream>& stream) const;
};

/// --task, --seed, --config and --set.
void addStoreFlags(CLI::App& command, StoreFlags& flags);

}  // namespace hybridcat::cli
