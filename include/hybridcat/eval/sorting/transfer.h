#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/progress.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/task_family.h"
#include "hybridcat/eval/statistics.h"
#include "hybridcat/knowledge/task_transfer.h"

namespace hybridcat::eval::sorting {

/// A second task on a family's objects (docs/results.md, "Two tasks on the same objects"):
/// hand over the objects whose feature `feature` is `characteristic` (action "hand-over"),
/// leave the others where they are ("leave").
struct HandOverTask {
  std::string feature;
  std::string characteristic;
};

/// Parses "FEATURE=CHARACTERISTIC" (e.g. "color=red") against the family's schema, with an
/// error naming the text and what the schema knows.
Result<HandOverTask> parseHandOverTask(std::string_view text, const TaskFamily& family);
/// "color=red".
std::string toString(const HandOverTask& task);
/// Every hand-over task a family's objects allow: one per characteristic that some but not
/// all of its types show, features in schema order.
std::vector<HandOverTask> handOverTasks(const TaskFamily& family);

/// The same objects with the second task's actions (hand-over, leave) and correct actions, by
/// each item's type in `family`; an item whose type the family does not know is an error.
Result<ObjectStream> handOverStream(const ObjectStream& stream,
                                    const TaskFamily& family,
                                    const HandOverTask& task);

/// A first task learned, then a second one on the same objects in another order, once starting
/// from the categories the first formed and once from nothing.
struct TransferExperimentOptions {
  /// The first task's experiment: its scenario (family, variant, objects), orders, seed,
  /// learner options, threads and baseline. Rule changes and flipped rewards are not applied.
  SortExperimentOptions first;
  HandOverTask second;
  knowledge::TransferOptions transfer;
};

/// One order of a transfer experiment.
struct TransferRun {
  RunMeasures first;         ///< the first task
  RunMeasures transferred;   ///< the second task, starting from the first's categories
  RunMeasures from_scratch;  ///< the second task, starting from nothing (same order and seed)
  std::optional<RunMeasures> baseline;  ///< LinUCB on the second task's order
  std::size_t categories_transferred = 0;
};

struct TransferSummary {
  std::size_t runs = 0;
  Percentiles first_wrong, transferred_wrong, scratch_wrong, baseline_wrong;
  /// Per order, the from-scratch run's wrong actions minus the transferred run's.
  Percentiles gain;
  /// Its mean over the orders, with a 95% interval: the margin by which transfer is ahead.
  MeanInterval mean_gain;
  std::size_t transfer_better = 0, equal = 0, transfer_worse = 0;
  double transferred_reached = 0.0, scratch_reached = 0.0;
  Percentiles categories_transferred;
};

struct TransferExperimentResult {
  std::vector<TransferRun> runs;  ///< in order
  TransferSummary summary;
};

/// Order i presents the first task's multiset (drawMultiset()) in orderRng(seed, i) to a learner
/// seeded learnerSeed(seed, i), as `hybridcat sort` does; the second task's stream, the same
/// objects with the second task's actions, is shuffled by a stream derived from that seed, and
/// both second-task learners (and the baseline) get one seed derived from it too.
Result<TransferExperimentResult> runTransferExperiment(const TransferExperimentOptions& options,
                                                       const ProgressCallback& progress = {});

}  // namespace hybridcat::eval::sorting
