#include "hybridcat/eval/sorting/experiment.h"

#include <atomic>
#include <limits>
#include <optional>
#include <string>

#include "../parallel_for.h"
#include "hybridcat/eval/sorting/image_objects.h"
#include "hybridcat/eval/stream_run.h"

namespace hybridcat::eval::sorting {

SortSummary summarise(const std::vector<RunRecord>& runs) {
  std::vector<double> wrong, to_desired, lower, last_wrong, categories;
  std::size_t reached = 0;
  for (const RunRecord& run : runs) {
    const RunMeasures& m = run.measures;
    wrong.push_back(static_cast<double>(m.wrong_actions));
    to_desired.push_back(m.steps_to_desired ? static_cast<double>(*m.steps_to_desired)
                                            : std::numeric_limits<double>::infinity());
    lower.push_back(static_cast<double>(m.lower_bound));
    last_wrong.push_back(static_cast<double>(m.last_wrong_step));
    categories.push_back(static_cast<double>(run.categories.size()));
    reached += m.reached;
  }
  SortSummary summary;
  summary.runs = runs.size();
  summary.wrong_actions = percentiles(wrong);
  summary.steps_to_desired = percentiles(to_desired);
  summary.lower_bound = percentiles(lower);
  summary.last_wrong_step = percentiles(last_wrong);
  summary.final_categories = percentiles(categories);
  for (const RunRecord& run : runs) {
    for (std::size_t c = 0; c < kWrongCauseCount; ++c) {
      summary.mean_wrong_by_cause[c] += static_cast<double>(run.measures.wrong_by_cause[c]);
    }
  }
  for (double& mean : summary.mean_wrong_by_cause) {
    mean = runs.empty() ? 0.0 : mean / static_cast<double>(runs.size());
  }
  std::vector<double> baseline, before, after, stable, baseline_after, baseline_stable;
  for (const RunRecord& run : runs) {
    if (run.baseline) baseline.push_back(static_cast<double>(run.baseline->wrong_actions));
    if (run.change) {
      before.push_back(static_cast<double>(run.change->wrong_before));
      after.push_back(static_cast<double>(run.change->wrong_after));
      stable.push_back(static_cast<double>(run.change->objects_to_stable));
    }
    if (run.baseline_change) {
      baseline_after.push_back(static_cast<double>(run.baseline_change->wrong_after));
      baseline_stable.push_back(static_cast<double>(run.baseline_change->objects_to_stable));
    }
  }
  if (!baseline.empty()) summary.baseline_wrong_actions = percentiles(baseline);
  if (!before.empty()) {
    summary.wrong_before_change = percentiles(before);
    summary.wrong_after_change = percentiles(after);
    summary.objects_to_stable = percentiles(stable);
  }
  if (!baseline_after.empty()) {
    summary.baseline_wrong_after_change = percentiles(baseline_after);
    summary.baseline_objects_to_stable = percentiles(baseline_stable);
  }
  summary.reached_fraction =
      runs.empty() ? 0.0 : static_cast<double>(reached) / static_cast<double>(runs.size());
  return summary;
}

Rng multisetRng(std::uint64_t seed) {
  return Rng(Rng::derive(seed, std::numeric_limits<std::uint64_t>::max() / 2));
}
Rng orderRng(std::uint64_t seed, std::size_t run) { return Rng(Rng::derive(seed, 2 * run)); }
std::uint64_t learnerSeed(std::uint64_t seed, std::size_t run) {
  return Rng::derive(seed, 2 * run + 1);
}

Rng redrawnMultisetRng(std::uint64_t seed, std::size_t run) {
  return Rng(Rng::derive(Rng::derive(seed, std::numeric_limits<std::uint64_t>::max() / 2), run));
}

Result<std::vector<ObjectStream>> makeExperimentMultisets(const SortExperimentOptions& options,
                                                          const ProgressCallback& progress) {
  if (options.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "permutations must be at least 1"};
  }
  const std::size_t count = options.redraw_objects ? options.permutations : 1;
  std::vector<ObjectStream> multisets;
  for (std::size_t i = 0; i < count; ++i) {
    Rng rng =
        options.redraw_objects ? redrawnMultisetRng(options.seed, i) : multisetRng(options.seed);
    // Pictures are rendered and perceived on the experiment's threads too.
    auto multiset = options.scenario.variant == SortingVariant::Images
                        ? makeImageMultiset(options.scenario, rng, options.threads)
                        : makeSortingMultiset(options.scenario, rng);
    if (!multiset) return multiset.error();
    multisets.push_back(std::move(*multiset));
    if (progress) progress(i + 1, count);
  }
  return multisets;
}

Result<RunRecord> runOrder(const ObjectStream& order,
                           const SortExperimentOptions& options,
                           std::uint64_t learner_seed) {
  auto run = runStream(order, options.learner, learner_seed);
  if (!run) return run;
  if (options.rule_change) {
    std::vector<char> wrong;
    for (const StepRecord& step : run->steps) wrong.push_back(step.wrong ? 1 : 0);
    run->change = changeMeasures(wrong, options.rule_change->at_object);
  }
  if (options.baseline) {
    std::vector<char> wrong;
    auto baseline = baselines::runLinUcb(order, *options.baseline, learner_seed, &wrong);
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
  return runPermutations(std::vector<ObjectStream>{multiset}, options, progress);
}

Result<SortExperimentResult> runPermutations(const std::vector<ObjectStream>& multisets,
                                             const SortExperimentOptions& options,
                                             const ProgressCallback& progress) {
  if (options.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "permutations must be at least 1"};
  }
  if (multisets.size() != 1 && multisets.size() != options.permutations) {
    return Error{ErrorCode::InvalidArgument, "need one multiset or one per order (" +
                                                 std::to_string(options.permutations) + "), got " +
                                                 std::to_string(multisets.size())};
  }
  if (auto error = options.learner.validate()) return *error;
  std::vector<std::optional<Result<RunRecord>>> results(options.permutations);
  std::atomic<std::size_t> done{0};
  detail::parallelFor(options.permutations, options.threads, [&](std::size_t i) {
    const ObjectStream& multiset = multisets[multisets.size() == 1 ? 0 : i];
    Rng order = orderRng(options.seed, i);
    ObjectStream presented = shuffled(multiset, order);
    if (options.rule_change) presented = withRuleChange(std::move(presented), *options.rule_change);
    auto run = runOrder(presented, options, learnerSeed(options.seed, i));
    if (run && !options.keep_steps) {
      run->steps.clear();
      run->steps.shrink_to_fit();
    }
    results[i] = std::move(run);
    if (progress) progress(++done, options.permutations);
  });
  SortExperimentResult result;
  for (auto& run : results) {
    if (!run->ok()) return run->error();
    result.runs.push_back(std::move(**run));
  }
  result.summary = summarise(result.runs);
  return result;
}

Result<SortExperimentResult> runSortExperiment(const SortExperimentOptions& options,
                                               const ProgressCallback& progress) {
  auto multisets = makeExperimentMultisets(options);
  if (!multisets) return multisets.error();
  return runPermutations(*multisets, options, progress);
}

}  // namespace hybridcat::eval::sorting
