#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/eval/sorting/experiment.h"

namespace hybridcat::eval::sorting {

/// A summary of runs as `hybridcat sort --json` prints it: percentiles of every measure, the
/// baseline's and, with a rule change, the measures before and after it.
nlohmann::json sortSummaryToJson(const SortSummary& summary);

}  // namespace hybridcat::eval::sorting
