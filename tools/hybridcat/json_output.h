#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/sweep.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::cli {

/// {"median", "p10", "p90"}; an infinite value (a run that never got there) becomes null.
nlohmann::json toJson(const eval::Percentiles& percentiles);
nlohmann::json toJson(const eval::sorting::SortSummary& summary);
nlohmann::json toJson(const knowledge::LearnerOptions& options);
/// One run: measures, final categories (with experiences by action name), final weights
/// (by attribute name) and, when `with_steps`, every step.
nlohmann::json toJson(const eval::RunRecord& run,
                      const Schema& schema,
                      const ActionSet& actions,
                      bool with_steps);

/// Attribute names for weights: the features, then "experience".
std::vector<std::string> attributeNames(const Schema& schema);

}  // namespace hybridcat::cli
