#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/sweep.h"

namespace hybridcat::cli {

/// Which cells were good in every variant: reached the desired categories in every order.
std::vector<bool> goodInEveryVariant(const std::vector<eval::SweepCell>& cells,
                                     std::size_t variants);

/// Writes DIR/sweep.csv, the gnuplot script and data, and renders DIR/sweep.png and
/// DIR/sweep.svg with gnuplot: per variant a panel over theta_mc and delta_aw, a cross where
/// the desired categories were not reached in every order, a dot colored by the median
/// objects needed where they were, and the region good in every variant outlined.
Status writeSweepOutputs(const std::string& directory,
                         const eval::SweepOptions& options,
                         const std::vector<eval::SweepCell>& cells);

}  // namespace hybridcat::cli
