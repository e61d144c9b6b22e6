#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/baselines/linucb.h"
#include "hybridcat/eval/progress.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/sorting/rule_change.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/statistics.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::eval::sorting {

/// The measures of several runs, summarised (paper: Evaluation of the proposed framework).
struct SortSummary {
  std::size_t runs = 0;
  Percentiles wrong_actions;
  /// Runs that never reached the desired categories count as infinite.
  Percentiles steps_to_desired;
  Percentiles lower_bound;
  Percentiles last_wrong_step;
  Percentiles final_categories;
  /// Changes of the rules the learner noticed per run (RunRecord::world_changes).
  Percentiles world_changes;
  /// With miscolored objects (count 0 otherwise): final categories holding nothing else.
  Percentiles miscolored_categories;
  double reached_fraction = 0.0;
  /// Mean wrong actions per run by cause (index: WrongCause).
  std::array<double, kWrongCauseCount> mean_wrong_by_cause{};
  /// The LinUCB baseline's wrong actions on the same streams (count 0 when it was not run).
  Percentiles baseline_wrong_actions;
  /// With a rule change (count 0 otherwise): wrong actions before and after it, and objects
  /// from it to the last wrong action, for the learner and the baseline.
  Percentiles wrong_before_change, wrong_after_change, objects_to_stable;
  Percentiles baseline_wrong_after_change, baseline_objects_to_stable;
};

SortSummary summarise(const std::vector<RunRecord>& runs);

/// summarise() as the runs come, in memory that does not grow with their number: each measure
/// kept as counts of its values (ValueCounts), so the summary of a million runs is exactly the
/// one summarise() gives for their records.
class SortSummariser {
 public:
  void add(const RunRecord& run);
  SortSummary summary() const;

 private:
  std::size_t runs_ = 0;
  std::size_t reached_ = 0;
  ValueCounts wrong_, to_desired_, lower_, last_wrong_, categories_, world_changes_, miscolored_;
  ValueCounts baseline_, before_, after_, stable_, baseline_after_, baseline_stable_;
  std::array<double, kWrongCauseCount> wrong_by_cause_{};
};

/// One fixed multiset of objects shown in several random orders.
struct SortExperimentOptions {
  SortingScenarioOptions scenario;
  /// Random orders of the multiset, >= 1.
  std::size_t permutations = 50;
  /// Seeds the multiset (uncertain features), every order and every learner.
  std::uint64_t seed = 1;
  knowledge::LearnerOptions learner;
  /// Worker threads; 0 uses every core. Results do not depend on it.
  std::size_t threads = 0;
  /// Keep every run's step records (for --json runs and plots); off saves memory in sweeps.
  bool keep_steps = true;
  /// How many runs' records the result keeps (the first ones); the summary covers every run
  /// whatever this is, so a long experiment needs memory for these alone.
  std::size_t kept_runs = std::numeric_limits<std::size_t>::max();
  /// Draw the objects anew for every order (uncertain features: new noise; images: new
  /// pictures), as a robot sees each object anew; off, every order presents one multiset.
  bool redraw_objects = false;
  /// The supervisor's rules change partway through every order.
  std::optional<RuleChange> rule_change;
  /// The share of rewards an inconsistent supervisor flips, in [0, 1]: each step's reward is
  /// the other one with this probability, the same steps for the learner and the baseline
  /// (flipSeed()); wrong actions are counted against the true map.
  double reward_flip_rate = 0.0;
  /// Also run the LinUCB baseline on every order, with these options.
  std::optional<baselines::LinUcbOptions> baseline = baselines::LinUcbOptions{};
};

/// One run of an experiment on a presented order: runStream() with `learner_seed`, the
/// baseline on the same order when asked (the same seed draws its ties), both with the same
/// flipped rewards when the options flip some, and the measures around a rule change when the
/// options have one (the order must already carry it).
Result<RunRecord> runOrder(const ObjectStream& order,
                           const SortExperimentOptions& options,
                           std::uint64_t learner_seed);

struct SortExperimentResult {
  std::vector<RunRecord> runs;  ///< in permutation order, the first kept_runs of them
  SortSummary summary;
};

/// The random streams of an experiment with seed `seed`: the multiset's uncertain features, the
/// order of run `run` (0-based) and the seed of that run's learner. `hybridcat stream` and
/// `hybridcat sort --stream` use the same, so a written stream reproduces a run exactly.
Rng multisetRng(std::uint64_t seed);
Rng orderRng(std::uint64_t seed, std::size_t run);
std::uint64_t learnerSeed(std::uint64_t seed, std::size_t run);
/// The seed of the flipped rewards of the run whose learner has `learner_seed`.
std::uint64_t flipSeed(std::uint64_t learner_seed);

/// The random stream of the multiset that order `run` presents when objects are redrawn.
Rng redrawnMultisetRng(std::uint64_t seed, std::size_t run);

/// The multiset that order `order` (0-based) presents: the experiment's one multiset (from
/// multisetRng()), or with `redraw_objects` the order's own (from redrawnMultisetRng()).
/// Pictures are rendered and perceived on `threads` threads (0: every core).
Result<ObjectStream> drawMultiset(const SortExperimentOptions& options,
                                  std::size_t order,
                                  std::size_t threads = 0);

/// Gives each order its multiset, called with the order's index (0-based) when that order
/// runs; the experiment's threads call it at once, so it must be safe to call concurrently.
using MultisetSource = std::function<Result<ObjectStream>(std::size_t order)>;

/// Builds the multisets of `options.scenario` and runs the permutations. Redrawn objects are
/// drawn as their orders run, so memory holds one batch of multisets whatever the count.
Result<SortExperimentResult> runSortExperiment(const SortExperimentOptions& options,
                                               const ProgressCallback& progress = {});

/// Runs `permutations` random orders of an existing multiset (e.g. one made by perception).
/// Run i shows the order drawn from Rng::derive(seed, 2 i) to a learner seeded with
/// Rng::derive(seed, 2 i + 1).
Result<SortExperimentResult> runPermutations(const ObjectStream& multiset,
                                             const SortExperimentOptions& options,
                                             const ProgressCallback& progress = {});

/// The same, order i presenting source(i).
Result<SortExperimentResult> runPermutations(const MultisetSource& source,
                                             const SortExperimentOptions& options,
                                             const ProgressCallback& progress = {});

}  // namespace hybridcat::eval::sorting
