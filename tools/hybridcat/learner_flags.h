#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/learner_options.h"

namespace CLI {
class App;
}

namespace hybridcat::cli {

/// The learner options every learning subcommand takes: a named configuration and
/// individual overrides.
struct LearnerFlags {
  std::string config = "default";      ///< a LearnerOptions preset name
  std::vector<std::string> overrides;  ///< "name=value"

  /// The configuration with the overrides applied, validated.
  Result<knowledge::LearnerOptions> resolve() const;
  /// As a person would type it: "default --set theta_mc=0.5".
  std::string describe() const;
};

/// --config (defaulting to flags.config as set by the caller) and --set.
void addLearnerFlags(CLI::App& command, LearnerFlags& flags);

/// "rho_ra=0 delta_aw=0.05 ..." for headers and provenance.
std::string describeOptions(const knowledge::LearnerOptions& options);

}  // namespace hybridcat::cli
