#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/sorting/experiment.h"

namespace hybridcat::eval::sorting {

/// The paper's parameter-sensitivity study: a grid over theta_mc and delta_aw, every cell run
/// on every variant and P permutations, the other parameters fixed (the paper: rho_ra = 0,
/// theta_mf = 0.3).
struct SweepOptions {
  std::vector<double> theta_mc;  ///< grid values, each in [-1, 1]
  std::vector<double> delta_aw;  ///< grid values, each >= 0
  std::vector<SortingVariant> variants{SortingVariant::Exact, SortingVariant::Uncertain};
  /// Options of every cell; theta_mc and delta_aw are overwritten by the grid.
  SortExperimentOptions base;

  /// Evenly spaced values from `first` to `last` (inclusive, within rounding) in `step`s.
  static std::vector<double> range(double first, double last, double step);

  std::optional<Error> validate() const;
};

struct SweepCell {
  double theta_mc = 0.0;
  double delta_aw = 0.0;
  SortingVariant variant = SortingVariant::Exact;
  SortSummary summary;
};

/// Runs every cell, all cores sharing the runs; cells come back in grid order (variant, then
/// theta_mc, then delta_aw) and do not depend on the thread count.
Result<std::vector<SweepCell>> runSweep(const SweepOptions& options,
                                        const ProgressCallback& progress = {});

/// A cell is good when at least this fraction of its runs reach the desired categories.
inline constexpr double kGoodReachedFraction = 0.9;

/// Which cells (of one variant's grid) were good in every variant; `cells` holds the variants'
/// grids one after another, as runSweep() returns them.
std::vector<bool> goodInEveryVariant(const std::vector<SweepCell>& cells, std::size_t variants);

/// sweep.csv (docs/file_formats.md): a header, then one line per cell; a percentile that no
/// run reached is empty.
void writeSweepCsv(const std::vector<SweepCell>& cells, std::ostream& out);

}  // namespace hybridcat::eval::sorting
