#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/sort_experiment.h"
#include "hybridcat/eval/sweep.h"
#include "hybridcat/knowledge/action_set.h"
#include "hybridcat/knowledge/learner_options.h"
#include "hybridcat/knowledge/schema.h"

namespace hybridcat::cli {

/// {"median", "p10", "p90"}; an infinite value (a run that never got there) becomes null.
nlohmann::json toJson(const eval::Percentiles& percentiles);
nlohmann::json toJson(const eval::SortSummary& summary);
nlohmann::json toJson(const knowledge::LearnerOptions& options);
/// One run: measures, final categories (with experiences by action name), final weights
/// (by attribute name) and, when `with_steps`, every step.
nlohmann::json toJson(const eval::RunRecord& run,
                      const knowledge::Schema& schema,
                      const knowledge::ActionSet& actions,
                      bool with_steps);

/// Attribute names for weights: the features, then "experience".
std::vector<std::string> attributeNames(const knowledge::Schema& schema);

}  // namespace hybridcat::cli
