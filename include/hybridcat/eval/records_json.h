#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/statistics.h"

namespace hybridcat::eval {

/// {"median", "p10", "p90"}; an infinite value (a run that never got there) becomes null.
nlohmann::json percentilesToJson(const Percentiles& percentiles);

/// One run: measures, final categories (with experiences by action name), final weights (by
/// attribute name) and, when `with_steps`, every step as "trace".
nlohmann::json runRecordToJson(const RunRecord& run, const Schema& schema,
                               const ActionSet& actions, bool with_steps);

}  // namespace hybridcat::eval
