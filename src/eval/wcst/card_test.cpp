#include "hybridcat/eval/wcst/card_test.h"

#include <algorithm>
#include <atomic>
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
    if (options.keep_trials) record.weights.push_back(weights);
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

WcstSummary summarise(const std::vector<TestRecord>& tests) {
  WcstSummary summary;
  summary.tests = tests.size();
  auto collect = [&](auto field) {
    std::vector<double> values;
    for (const TestRecord& test : tests) values.push_back(static_cast<double>(field(test)));
    return percentiles(values);
  };
  summary.cards = collect([](const TestRecord& t) { return t.score.cards; });
  summary.errors = collect([](const TestRecord& t) { return t.score.errors; });
  summary.perseverative_responses =
      collect([](const TestRecord& t) { return t.score.perseverative_responses; });
  summary.perseverative_errors =
      collect([](const TestRecord& t) { return t.score.perseverative_errors; });
  summary.nonperseverative_errors =
      collect([](const TestRecord& t) { return t.score.nonperseverative_errors; });
  summary.simple_perseverative_errors =
      collect([](const TestRecord& t) { return t.score.simple_perseverative_errors; });
  summary.categories_completed =
      collect([](const TestRecord& t) { return t.score.categories_completed; });
  summary.trials_to_first_category = collect([](const TestRecord& t) {
    return t.score.trials_to_first_category ? static_cast<double>(*t.score.trials_to_first_category)
                                            : std::numeric_limits<double>::infinity();
  });
  summary.failures_to_maintain_set =
      collect([](const TestRecord& t) { return t.score.failures_to_maintain_set; });
  summary.final_categories = collect([](const TestRecord& t) { return t.final_categories; });
  std::size_t completed = 0;
  for (const TestRecord& test : tests) completed += test.score.completed;
  std::size_t changes = 0, highest = 0;
  for (const TestRecord& test : tests) {
    changes += test.rule_changes;
    highest += test.rule_weight_highest;
  }
  summary.rule_weight_highest_fraction =
      changes == 0 ? 0.0 : static_cast<double>(highest) / static_cast<double>(changes);
  summary.completed_fraction =
      tests.empty() ? 0.0 : static_cast<double>(completed) / static_cast<double>(tests.size());
  return summary;
}

Result<std::vector<TestRecord>> runTests(const TestOptions& options,
                                         std::uint64_t first_seed,
                                         std::size_t count,
                                         std::size_t threads,
                                         const ProgressCallback& progress) {
  if (count == 0) return Error{ErrorCode::InvalidArgument, "seeds must be at least 1"};
  if (auto error = options.protocol.validate()) return *error;
  if (auto error = options.learner.validate()) return *error;
  std::vector<std::optional<Result<TestRecord>>> results(count);
  std::atomic<std::size_t> done{0};
  detail::parallelFor(count, threads, [&](std::size_t i) {
    results[i] = runTest(options, first_seed + i);
    if (progress) progress(++done, count);
  });
  std::vector<TestRecord> tests;
  for (auto& result : results) {
    if (!result->ok()) return result->error();
    tests.push_back(std::move(**result));
  }
  return tests;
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
