#include "hybridcat/eval/sorting/sweep.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

#include "../parallel_for.h"
#include "hybridcat/eval/baselines/linucb.h"
#include "hybridcat/eval/stream_run.h"

namespace hybridcat::eval::sorting {

std::vector<double> SweepOptions::range(double first, double last, double step) {
  std::vector<double> values;
  if (!(step > 0.0) || last < first) return values;
  const auto n = static_cast<std::size_t>(std::floor((last - first) / step + 1e-9));
  for (std::size_t i = 0; i <= n; ++i) {
    // Round to 1e-9 so that 0.1 * 3 prints as 0.3.
    values.push_back(std::round((first + step * static_cast<double>(i)) * 1e9) / 1e9);
  }
  return values;
}

std::optional<Error> SweepOptions::validate() const {
  if (theta_mc.empty() || delta_aw.empty()) {
    return Error{ErrorCode::InvalidArgument, "sweep: the theta_mc and delta_aw grids are empty"};
  }
  if (variants.empty()) return Error{ErrorCode::InvalidArgument, "sweep: no variants"};
  if (base.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "sweep: permutations must be at least 1"};
  }
  for (double t : theta_mc) {
    knowledge::LearnerOptions o = base.learner;
    o.theta_mc = t;
    if (auto error = o.validate()) return error;
  }
  for (double d : delta_aw) {
    knowledge::LearnerOptions o = base.learner;
    o.delta_aw = d;
    if (auto error = o.validate()) return error;
  }
  return base.scenario.validate();
}

Result<std::vector<SweepCell>> runSweep(const SweepOptions& options,
                                        const ProgressCallback& progress) {
  if (auto error = options.validate()) return *error;
  // One multiset per variant, shared by every cell, so cells differ only in parameters.
  std::vector<ObjectStream> multisets;
  for (SortingVariant variant : options.variants) {
    SortingScenarioOptions scenario = options.base.scenario;
    scenario.variant = variant;
    Rng rng = multisetRng(options.base.seed);
    auto multiset = makeSortingMultiset(scenario, rng);
    if (!multiset) return multiset.error();
    multisets.push_back(std::move(*multiset));
  }
  std::vector<SweepCell> cells;
  for (SortingVariant variant : options.variants) {
    for (double t : options.theta_mc) {
      for (double d : options.delta_aw) cells.push_back({t, d, variant, {}});
    }
  }
  const std::size_t per_cell = options.base.permutations;
  const std::size_t jobs = cells.size() * per_cell;
  // Every run of every cell is one job, so all cores stay busy to the end; each run is
  // summarised into its cell as it ends, so memory does not grow with the runs.
  std::vector<SortSummariser> summarisers(cells.size());
  std::vector<std::mutex> cell_locks(cells.size());
  std::mutex error_lock;
  std::optional<Error> first_error;
  std::atomic<std::size_t> done{0};
  const std::size_t cells_per_variant = options.theta_mc.size() * options.delta_aw.size();
  detail::parallelFor(jobs, options.base.threads, [&](std::size_t job) {
    const std::size_t c = job / per_cell;
    const std::size_t i = job % per_cell;
    knowledge::LearnerOptions learner = options.base.learner;
    learner.theta_mc = cells[c].theta_mc;
    learner.delta_aw = cells[c].delta_aw;
    Rng order = orderRng(options.base.seed, i);
    auto run = runStream(shuffled(multisets[c / cells_per_variant], order), learner,
                         learnerSeed(options.base.seed, i));
    if (run) {
      const std::lock_guard lock(cell_locks[c]);
      summarisers[c].add(*run);
    } else {
      const std::lock_guard lock(error_lock);
      if (!first_error) first_error = run.error();
    }
    if (progress) progress(++done, jobs);
  });
  if (first_error) return *first_error;
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c].summary = summarisers[c].summary();
  // The baseline depends on no cell: one run per order and variant, on the cells' own orders.
  if (options.base.baseline) {
    for (std::size_t v = 0; v < multisets.size(); ++v) {
      ValueCounts wrong;
      for (std::size_t i = 0; i < per_cell; ++i) {
        Rng order = orderRng(options.base.seed, i);
        auto run = baselines::runLinUcb(shuffled(multisets[v], order), *options.base.baseline,
                                        learnerSeed(options.base.seed, i));
        if (!run) return run.error();
        wrong.add(static_cast<double>(run->wrong_actions));
      }
      const Percentiles baseline = wrong.percentiles();
      for (std::size_t c = v * cells_per_variant; c < (v + 1) * cells_per_variant; ++c) {
        cells[c].summary.baseline_wrong_actions = baseline;
      }
    }
  }
  return cells;
}

std::vector<bool> goodInEveryVariant(const std::vector<SweepCell>& cells, std::size_t variants) {
  const std::size_t per_variant = cells.size() / variants;
  std::vector<bool> good(per_variant, true);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].summary.reached_fraction < kGoodReachedFraction) good[c % per_variant] = false;
  }
  return good;
}

namespace {

// Six significant digits, as an ostream writes them; empty for a percentile no run reached.
std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

void writeSweepCsv(const std::vector<SweepCell>& cells, std::ostream& out) {
  out << "variant,theta_mc,delta_aw,runs,reached_fraction,steps_to_desired_median,"
         "steps_to_desired_p10,steps_to_desired_p90,wrong_actions_median,wrong_actions_p10,"
         "wrong_actions_p90,lower_bound_median,final_categories_median\n";
  for (const auto& cell : cells) {
    const auto& s = cell.summary;
    out << toString(cell.variant) << ',' << csvNumber(cell.theta_mc) << ','
        << csvNumber(cell.delta_aw) << ',' << s.runs << ',' << csvNumber(s.reached_fraction) << ','
        << csvNumber(s.steps_to_desired.median) << ',' << csvNumber(s.steps_to_desired.p10) << ','
        << csvNumber(s.steps_to_desired.p90) << ',' << csvNumber(s.wrong_actions.median) << ','
        << csvNumber(s.wrong_actions.p10) << ',' << csvNumber(s.wrong_actions.p90) << ','
        << csvNumber(s.lower_bound.median) << ',' << csvNumber(s.final_categories.median) << '\n';
  }
}

}  // namespace hybridcat::eval::sorting
