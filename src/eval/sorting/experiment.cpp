#include "hybridcat/eval/sorting/experiment.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>
#include <string>

#include "../parallel_for.h"
#include "hybridcat/eval/reward_noise.h"
#include "hybridcat/eval/sorting/image_objects.h"
#include "hybridcat/eval/stream_run.h"

namespace hybridcat::eval::sorting {

void SortSummariser::add(const RunRecord& run) {
  const RunMeasures& m = run.measures;
  ++runs_;
  reached_ += m.reached;
  wrong_.add(static_cast<double>(m.wrong_actions));
  to_desired_.add(m.steps_to_desired ? static_cast<double>(*m.steps_to_desired)
                                     : std::numeric_limits<double>::infinity());
  lower_.add(static_cast<double>(m.lower_bound));
  last_wrong_.add(static_cast<double>(m.last_wrong_step));
  categories_.add(static_cast<double>(run.categories.size()));
  world_changes_.add(static_cast<double>(run.world_changes));
  if (run.miscolored_categories) miscolored_.add(static_cast<double>(*run.miscolored_categories));
  // Whole numbers: their sum in a double is exact, whatever the order the runs come in.
  for (std::size_t c = 0; c < kWrongCauseCount; ++c) {
    wrong_by_cause_[c] += static_cast<double>(m.wrong_by_cause[c]);
  }
  if (run.baseline) baseline_.add(static_cast<double>(run.baseline->wrong_actions));
  if (run.change) {
    before_.add(static_cast<double>(run.change->wrong_before));
    after_.add(static_cast<double>(run.change->wrong_after));
    stable_.add(static_cast<double>(run.change->objects_to_stable));
  }
  if (run.baseline_change) {
    baseline_after_.add(static_cast<double>(run.baseline_change->wrong_after));
    baseline_stable_.add(static_cast<double>(run.baseline_change->objects_to_stable));
  }
}

SortSummary SortSummariser::summary() const {
  SortSummary summary;
  summary.runs = runs_;
  summary.wrong_actions = wrong_.percentiles();
  summary.steps_to_desired = to_desired_.percentiles();
  summary.lower_bound = lower_.percentiles();
  summary.last_wrong_step = last_wrong_.percentiles();
  summary.final_categories = categories_.percentiles();
  summary.world_changes = world_changes_.percentiles();
  if (miscolored_.count() > 0) summary.miscolored_categories = miscolored_.percentiles();
  for (std::size_t c = 0; c < kWrongCauseCount; ++c) {
    summary.mean_wrong_by_cause[c] =
        runs_ == 0 ? 0.0 : wrong_by_cause_[c] / static_cast<double>(runs_);
  }
  if (baseline_.count() > 0) summary.baseline_wrong_actions = baseline_.percentiles();
  if (before_.count() > 0) {
    summary.wrong_before_change = before_.percentiles();
    summary.wrong_after_change = after_.percentiles();
    summary.objects_to_stable = stable_.percentiles();
  }
  if (baseline_after_.count() > 0) {
    summary.baseline_wrong_after_change = baseline_after_.percentiles();
    summary.baseline_objects_to_stable = baseline_stable_.percentiles();
  }
  summary.reached_fraction =
      runs_ == 0 ? 0.0 : static_cast<double>(reached_) / static_cast<double>(runs_);
  return summary;
}

SortSummary summarise(const std::vector<RunRecord>& runs) {
  SortSummariser summariser;
  for (const RunRecord& run : runs) summariser.add(run);
  return summariser.summary();
}

Rng multisetRng(std::uint64_t seed) {
  return Rng(Rng::derive(seed, std::numeric_limits<std::uint64_t>::max() / 2));
}
Rng orderRng(std::uint64_t seed, std::size_t run) { return Rng(Rng::derive(seed, 2 * run)); }
std::uint64_t learnerSeed(std::uint64_t seed, std::size_t run) {
  return Rng::derive(seed, 2 * run + 1);
}

std::uint64_t flipSeed(std::uint64_t learner_seed) {
  return Rng::derive(learner_seed, std::numeric_limits<std::uint64_t>::max() / 3);
}

Rng redrawnMultisetRng(std::uint64_t seed, std::size_t run) {
  return Rng(Rng::derive(Rng::derive(seed, std::numeric_limits<std::uint64_t>::max() / 2), run));
}

Result<ObjectStream> drawMultiset(const SortExperimentOptions& options,
                                  std::size_t order,
                                  std::size_t threads) {
  Rng rng =
      options.redraw_objects ? redrawnMultisetRng(options.seed, order) : multisetRng(options.seed);
  return options.scenario.variant == SortingVariant::Images
             ? makeImageMultiset(options.scenario, rng, threads)
             : makeSortingMultiset(options.scenario, rng);
}

Result<RunRecord> runOrder(const ObjectStream& order,
                           const SortExperimentOptions& options,
                           std::uint64_t learner_seed) {
  if (auto error = checkFlipRate(options.reward_flip_rate, "reward flip rate")) return *error;
  const std::vector<char> flipped =
      flippedRewards(options.reward_flip_rate > 0.0 ? order.items.size() : 0,
                     options.reward_flip_rate, flipSeed(learner_seed));
  auto run = runStream(order, options.learner, learner_seed, flipped);
  if (!run) return run;
  if (std::any_of(order.items.begin(), order.items.end(),
                  [](const StreamItem& item) { return isMiscolored(item.type); })) {
    run->miscolored_categories = static_cast<std::size_t>(
        std::count_if(run->categories.begin(), run->categories.end(), [](const auto& category) {
          return std::all_of(category.members.begin(), category.members.end(),
                             [](const auto& member) { return isMiscolored(member.first); });
        }));
  }
  if (options.rule_change) {
    std::vector<char> wrong;
    for (const StepRecord& step : run->steps) wrong.push_back(step.wrong ? 1 : 0);
    run->change = changeMeasures(wrong, options.rule_change->at_object);
  }
  if (options.baseline) {
    std::vector<char> wrong;
    auto baseline = baselines::runLinUcb(order, *options.baseline, learner_seed, &wrong, flipped);
    if (!baseline) return baseline.error();
    run->baseline = *baseline;
    if (options.rule_change) {
      run->baseline_change = changeMeasures(wrong, options.rule_change->at_object);
    }
  }
  return run;
}

Result<SortExperimentResult> runPermutations(const ObjectStream& multiset,
                                             const SortExperimentOptions& options,
                                             const ProgressCallback& progress) {
  // A copy per order costs little beside the run that learns it.
  return runPermutations([&multiset](std::size_t) -> Result<ObjectStream> { return multiset; },
                         options, progress);
}

Result<SortExperimentResult> runPermutations(const MultisetSource& source,
                                             const SortExperimentOptions& options,
                                             const ProgressCallback& progress) {
  if (options.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "permutations must be at least 1"};
  }
  if (auto error = options.learner.validate()) return *error;
  // The orders run in batches, each summarised as it ends, so that memory holds one batch and
  // the kept records; a batch is large enough to keep every thread busy.
  const std::size_t batch = std::min<std::size_t>(options.permutations, 4096);
  std::vector<std::optional<Result<RunRecord>>> results(batch);
  SortExperimentResult result;
  SortSummariser summariser;
  std::atomic<std::size_t> done{0};
  for (std::size_t first = 0; first < options.permutations; first += batch) {
    const std::size_t count = std::min(batch, options.permutations - first);
    detail::parallelFor(count, options.threads, [&](std::size_t k) {
      const std::size_t i = first + k;
      auto multiset = source(i);
      if (!multiset) {
        results[k] = Result<RunRecord>(multiset.error());
        if (progress) progress(++done, options.permutations);
        return;
      }
      Rng order = orderRng(options.seed, i);
      ObjectStream presented = shuffled(*multiset, order);
      if (options.rule_change) {
        presented = withRuleChange(std::move(presented), *options.rule_change);
      }
      auto run = runOrder(presented, options, learnerSeed(options.seed, i));
      if (run && (!options.keep_steps || i >= options.kept_runs)) {
        run->steps.clear();
        run->steps.shrink_to_fit();
      }
      results[k] = std::move(run);
      if (progress) progress(++done, options.permutations);
    });
    for (std::size_t k = 0; k < count; ++k) {
      Result<RunRecord>& run = *results[k];
      if (!run.ok()) return run.error();
      summariser.add(*run);
      if (first + k < options.kept_runs) result.runs.push_back(std::move(*run));
      results[k].reset();
    }
  }
  result.summary = summariser.summary();
  return result;
}

Result<SortExperimentResult> runSortExperiment(const SortExperimentOptions& options,
                                               const ProgressCallback& progress) {
  if (options.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "permutations must be at least 1"};
  }
  if (options.redraw_objects) {
    // Each order draws its own on its thread, so pictures render one thread each.
    return runPermutations(
        [&options](std::size_t order) { return drawMultiset(options, order, 1); }, options,
        progress);
  }
  auto multiset = drawMultiset(options, 0, options.threads);
  if (!multiset) return multiset.error();
  return runPermutations(*multiset, options, progress);
}

}  // namespace hybridcat::eval::sorting
