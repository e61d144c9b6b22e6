#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/eval/sorting/experiment.h"

namespace hybridcat::eval::sorting {

/// A summary of runs as `hybridcat sort --json` prints it: percentiles of every measure, the
/// baseline's and, with a rule change, the measures before and after it.
nlohmann::json sortSummaryToJson(const SortSummary& summary);

/// What `hybridcat sort --json` prints and hybridcat.sorting.run() returns: the seed, the
/// learner's options, the rule change when there is one, the summary and every run (each with
/// its steps when `steps`). The tool adds its provenance and a description of the input.
nlohmann::json sortDocument(const SortExperimentResult& result,
                            const ObjectStream& multiset,
                            const SortExperimentOptions& experiment,
                            bool steps);

}  // namespace hybridcat::eval::sorting
