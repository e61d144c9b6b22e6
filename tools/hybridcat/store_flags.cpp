#include "store_flags.h"

#include <CLI/CLI.hpp>
#include <tuple>

#include "cli_support.h"
#include "hybridcat/eval/builtin_tasks.h"

namespace hybridcat::cli {

Result<session::NewStore> StoreFlags::newStore(const std::optional<ObjectStream>& stream) const {
  auto options = learner.resolve();
  if (!options) return options.error();
  session::NewStore start;
  start.options = *options;
  start.seed = seed;
  if (stream) {
    start.schema = stream->schema;
    start.actions = stream->actions;
  } else {
    auto builtin = eval::builtinTask(task);
    if (!builtin) return builtin.error();
    std::tie(start.schema, start.actions) = *builtin;
  }
  return start;
}

void addStoreFlags(CLI::App& command, StoreFlags& flags) {
  command
      .add_option("--task", flags.task,
                  "features and actions of a new store: sorting or wcst (a --stream "
                  "defines its own)")
      ->capture_default_str();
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
