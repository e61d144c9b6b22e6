#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/sorting/rule_change.h"
#include "hybridcat/eval/sorting/scenario.h"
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
  std::string family = "sorting";
  double miscolor = 0.0;
  double second_best = 0.0;
  /// How the Images variant perceives its rendered objects.
  PerceptionFlags perception;

  /// Scenario options for `variant`, or an error naming the bad flag or model file.
  Result<eval::sorting::SortingScenarioOptions> resolve(
      eval::sorting::SortingVariant variant) const;
};

void addScenarioFlags(CLI::App& command, ScenarioFlags& flags);

/// --rule-change: the supervisor's rules change partway through every order (sort, stream).
struct RuleChangeFlag {
  std::string text;  ///< "STEP:TYPE=ACTION,..."; empty for none

  /// The change for streams of `multiset`'s types and actions; nullopt when none was given.
  Result<std::optional<eval::sorting::RuleChange>> resolve(const ObjectStream& multiset) const;
};

void addRuleChangeFlag(CLI::App& command, RuleChangeFlag& flag);

/// "variant exact, 100 objects (17 red-apple, ...)": the types of a multiset in order.
std::string describeMultiset(const ObjectStream& multiset);

}  // namespace hybridcat::cli
