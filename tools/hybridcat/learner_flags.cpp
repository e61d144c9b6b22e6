#include "learner_flags.h"

#include <CLI/CLI.hpp>

namespace hybridcat::cli {

Result<knowledge::LearnerOptions> LearnerFlags::resolve() const {
  auto options = knowledge::LearnerOptions::preset(config);
  if (!options) return options.error();
  if (auto status = knowledge::applyAssignments(*options, overrides); !status) {
    return Error{status.error().code, "--set: " + status.error().message};
  }
  return options;
}

void addLearnerFlags(CLI::App& command, LearnerFlags& flags) {
  command
      .add_option("--config", flags.config,
                  "learner configuration: 'default' (hybridcat's), 'reference' (the paper "
                  "read literally) or 'relearning' (for a world whose rules change)")
      ->capture_default_str();
  command.add_option("--set", flags.overrides,
                     "override one learner option, name=value (repeatable; list them with "
                     "'hybridcat params')");
}

std::string describeOptions(const knowledge::LearnerOptions& options) {
  std::string text;
  for (const auto& parameter : knowledge::learnerParameters()) {
    if (!text.empty()) text += ' ';
    text += parameter.name + "=" + knowledge::getParameter(options, parameter.name).value();
  }
  return text;
}

std::string LearnerFlags::describe() const {
  std::string text = config;
  for (const std::string& o : overrides) text.append(" --set ").append(o);
  return text;
}

}  // namespace hybridcat::cli
