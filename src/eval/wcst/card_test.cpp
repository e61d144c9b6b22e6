#include "hybridcat/eval/wcst/card_test.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>

#include "../parallel_for.h"

namespace hybridcat::eval::wcst {

Result<TestRecord> runTest(const TestOptions& options, std::uint64_t seed) {
  if (auto error = options.protocol.validate()) return *error;
  auto agent = makeAgent(options.agent, options.learner, options.protocol.run_length,
                         Rng::derive(seed, 1), options.key_cards);
  if (!agent) return agent.error();
  Examiner examiner(options.protocol, Rng::derive(seed, 0));
  TestRecord record;
  record.seed = seed;
  std::vector<Trial> trials;
  while (examiner.running()) {
    Trial trial;
    trial.card = examiner.nextCard();
    trial.rule = examiner.rule();
    trial.category = examiner.categoriesCompleted();
    trial.pile = (*agent)->choose(trial.card);
    trial.correct = examiner.sort(trial.pile);
    if (auto status = (*agent)->feedback(trial.card, trial.pile, trial.correct); !status) {
      return status.error();
    }
    trials.push_back(trial);
    const std::vector<double> weights = (*agent)->weights();
    if (examiner.categoriesCompleted() > trial.category && weights.size() > kDimensionCount) {
      // This card completed the category: which feature weighs most just before the change?
      ++record.rule_changes;
      const auto highest = std::max_element(weights.begin(), weights.begin() + kDimensionCount);
      const auto rule = static_cast<std::size_t>(trial.rule);
      record.rule_weight_highest +=
          *highest == weights[rule] &&
          std::count(weights.begin(), weights.begin() + kDimensionCount, *highest) == 1;
    }
    if (options.keep_trials) {
      record.weights.push_back(weights);
      record.noticed_change.push_back((*agent)->noticedChange() ? 1 : 0);
    }
  }
  record.score = scoreTest(trials, options.protocol.run_length, options.protocol.categories);
  record.final_categories = (*agent)->categories();
  if (options.keep_trials) {
    record.trials = std::move(trials);
  } else {
    record.score.perseverative.clear();
  }
  return record;
}

void WcstSummariser::add(const TestRecord& test) {
  const Score& s = test.score;
  ++tests_;
  completed_ += s.completed;
  rule_changes_ += test.rule_changes;
  rule_weight_highest_ += test.rule_weight_highest;
  cards_.add(static_cast<double>(s.cards));
  errors_.add(static_cast<double>(s.errors));
  perseverative_responses_.add(static_cast<double>(s.perseverative_responses));
  perseverative_errors_.add(static_cast<double>(s.perseverative_errors));
  nonperseverative_errors_.add(static_cast<double>(s.nonperseverative_errors));
  simple_perseverative_errors_.add(static_cast<double>(s.simple_perseverative_errors));
  categories_completed_.add(static_cast<double>(s.categories_completed));
  trials_to_first_category_.add(s.trials_to_first_category
                                    ? static_cast<double>(*s.trials_to_first_category)
                                    : std::numeric_limits<double>::infinity());
  failures_to_maintain_set_.add(static_cast<double>(s.failures_to_maintain_set));
  final_categories_.add(static_cast<double>(test.final_categories));
}

WcstSummary WcstSummariser::summary() const {
  WcstSummary summary;
  summary.tests = tests_;
  summary.cards = cards_.percentiles();
  summary.errors = errors_.percentiles();
  summary.perseverative_responses = perseverative_responses_.percentiles();
  summary.perseverative_errors = perseverative_errors_.percentiles();
  summary.nonperseverative_errors = nonperseverative_errors_.percentiles();
  summary.simple_perseverative_errors = simple_perseverative_errors_.percentiles();
  summary.categories_completed = categories_completed_.percentiles();
  summary.trials_to_first_category = trials_to_first_category_.percentiles();
  summary.failures_to_maintain_set = failures_to_maintain_set_.percentiles();
  summary.final_categories = final_categories_.percentiles();
  summary.rule_weight_highest_fraction =
      rule_changes_ == 0
          ? 0.0
          : static_cast<double>(rule_weight_highest_) / static_cast<double>(rule_changes_);
  summary.completed_fraction =
      tests_ == 0 ? 0.0 : static_cast<double>(completed_) / static_cast<double>(tests_);
  return summary;
}

WcstSummary summarise(const std::vector<TestRecord>& tests) {
  WcstSummariser summariser;
  for (const TestRecord& test : tests) summariser.add(test);
  return summariser.summary();
}

Result<SummarisedTests> runAndSummariseTests(const TestOptions& options,
                                             std::uint64_t first_seed,
                                             std::size_t count,
                                             std::size_t threads,
                                             std::size_t kept,
                                             const ProgressCallback& progress) {
  if (count == 0) return Error{ErrorCode::InvalidArgument, "seeds must be at least 1"};
  if (auto error = options.protocol.validate()) return *error;
  if (auto error = options.learner.validate()) return *error;
  // Batches large enough to keep every thread busy, each summarised as it ends.
  const std::size_t batch = std::min<std::size_t>(count, 4096);
  std::vector<std::optional<Result<TestRecord>>> results(batch);
  SummarisedTests out;
  WcstSummariser summariser;
  std::atomic<std::size_t> done{0};
  for (std::size_t first = 0; first < count; first += batch) {
    const std::size_t size = std::min(batch, count - first);
    detail::parallelFor(size, threads, [&](std::size_t k) {
      results[k] = runTest(options, first_seed + first + k);
      if (progress) progress(++done, count);
    });
    for (std::size_t k = 0; k < size; ++k) {
      Result<TestRecord>& test = *results[k];
      if (!test.ok()) return test.error();
      summariser.add(*test);
      if (first + k < kept) out.tests.push_back(std::move(*test));
      results[k].reset();
    }
  }
  out.summary = summariser.summary();
  return out;
}

Result<std::vector<TestRecord>> runTests(const TestOptions& options,
                                         std::uint64_t first_seed,
                                         std::size_t count,
                                         std::size_t threads,
                                         const ProgressCallback& progress) {
  auto run = runAndSummariseTests(options, first_seed, count, threads, count, progress);
  if (!run) return run.error();
  return std::move(run->tests);
}

std::span<const SummaryMeasure> summaryMeasures() {
  static constexpr SummaryMeasure kMeasures[] = {
      {"cards", &WcstSummary::cards},
      {"categories_completed", &WcstSummary::categories_completed},
      {"errors", &WcstSummary::errors},
      {"perseverative_responses", &WcstSummary::perseverative_responses},
      {"perseverative_errors", &WcstSummary::perseverative_errors},
      {"nonperseverative_errors", &WcstSummary::nonperseverative_errors},
      {"simple_perseverative_errors", &WcstSummary::simple_perseverative_errors},
      {"trials_to_first_category", &WcstSummary::trials_to_first_category},
      {"failures_to_maintain_set", &WcstSummary::failures_to_maintain_set},
      {"final_categories", &WcstSummary::final_categories},
  };
  return kMeasures;
}

}  // namespace hybridcat::eval::wcst
