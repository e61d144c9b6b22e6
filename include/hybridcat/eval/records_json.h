#pragma once

// The records of runs as JSON and CSV, the one encoding that every command writes.

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/statistics.h"

namespace hybridcat::eval {

/// {"median", "p10", "p90"}; an infinite value (a run that never got there) becomes null.
nlohmann::json percentilesToJson(const Percentiles& percentiles);

/// One run: measures, final categories (with experiences by action name), final weights (by
/// attribute name) and, when `with_steps`, every step as "trace".
nlohmann::json runRecordToJson(const RunRecord& run,
                               const Schema& schema,
                               const ActionSet& actions,
                               bool with_steps);

/// `hybridcat sort --csv`: a header, then one line per run (1-based) with its measures; the
/// baseline's and the rule change's columns are empty where they were not measured.
void writeRunsCsv(const std::vector<RunRecord>& runs, std::ostream& out);

}  // namespace hybridcat::eval
