#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/provenance.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/sorting/sweep.h"

namespace hybridcat::cli {

/// Writes DIR/sweep.csv (its first line the provenance), the gnuplot script and data, and renders
/// DIR/sweep.png and DIR/sweep.svg with gnuplot: per variant a panel over theta_mc and delta_aw, a
/// cross where the median run does not reach the desired categories, a dot colored by the median
/// objects needed where it does, and the region good in every variant outlined.
Status writeSweepOutputs(const std::string& directory,
                         const eval::sorting::SweepOptions& options,
                         const std::vector<eval::sorting::SweepCell>& cells,
                         const Provenance& provenance);

}  // namespace hybridcat::cli
