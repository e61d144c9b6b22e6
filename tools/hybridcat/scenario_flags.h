#pragma once

#include <cstdint>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/sorting_scenario.h"
#include "perception_flags.h"

namespace CLI {
class App;
}

namespace hybridcat::cli {

/// The sorting scenario's options, shared by sort, stream and sweep.
struct ScenarioFlags {
  std::size_t objects = 100;
  std::string frequencies = "1,1,1,1,1,1";
  std::uint64_t seed = 1;
  /// How the Images variant perceives its rendered objects.
  PerceptionFlags perception;

  /// Scenario options for `variant`, or an error naming the bad flag or model file.
  Result<eval::SortingScenarioOptions> resolve(eval::SortingVariant variant) const;
};

void addScenarioFlags(CLI::App& command, ScenarioFlags& flags);

}  // namespace hybridcat::cli
