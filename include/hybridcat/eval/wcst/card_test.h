#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/statistics.h"
#include "hybridcat/eval/wcst/agents.h"
#include "hybridcat/eval/wcst/protocol.h"
#include "hybridcat/eval/wcst/scoring.h"

namespace hybridcat::eval::wcst {

struct TestOptions {
  Protocol protocol = Protocol::paper();
  AgentKind agent = AgentKind::Learner;
  knowledge::LearnerOptions learner;
  KeyCards key_cards = KeyCards::Shown;
  /// Keep every trial and the weights after every card (for plots); off saves memory.
  bool keep_trials = true;
};

/// One administered test.
struct TestRecord {
  std::uint64_t seed = 0;
  Score score;
  std::vector<Trial> trials;
  /// Weights after each card (learner only): color, form, number, experience.
  std::vector<std::vector<double>> weights;
  /// Per card (learner only): 1 when its feedback made the learner notice a world change.
  std::vector<std::uint8_t> noticed_change;
  std::size_t final_categories = 0;
  /// Rule changes, and how many found the completed category's feature with the highest of
  /// the three feature weights (learner only; the paper's observation, chance is 1/3).
  std::size_t rule_changes = 0;
  std::size_t rule_weight_highest = 0;
};

/// Deals the deck from Rng::derive(seed, 0) and seeds the agent with Rng::derive(seed, 1), so
/// every agent sees the same cards for the same seed.
Result<TestRecord> runTest(const TestOptions& options, std::uint64_t seed);

struct WcstSummary {
  std::size_t tests = 0;
  Percentiles cards, errors, perseverative_responses, perseverative_errors, nonperseverative_errors,
      simple_perseverative_errors, categories_completed, trials_to_first_category,
      failures_to_maintain_set, final_categories;
  double completed_fraction = 0.0;
  /// Over all rule changes of all tests: the fraction where the completed rule's feature had
  /// the highest feature weight (learner only).
  double rule_weight_highest_fraction = 0.0;
};
WcstSummary summarise(const std::vector<TestRecord>& tests);

/// summarise() as the tests come, in memory that does not grow with their number (each score
/// kept as counts of its values); its summary is exactly summarise()'s of the same tests.
class WcstSummariser {
 public:
  void add(const TestRecord& test);
  WcstSummary summary() const;

 private:
  std::size_t tests_ = 0, completed_ = 0, rule_changes_ = 0, rule_weight_highest_ = 0;
  ValueCounts cards_, errors_, perseverative_responses_, perseverative_errors_,
      nonperseverative_errors_, simple_perseverative_errors_, categories_completed_,
      trials_to_first_category_, failures_to_maintain_set_, final_categories_;
};

/// A measure of WcstSummary and its name in tables, JSON and CSV ("perseverative_errors").
struct SummaryMeasure {
  const char* name;
  Percentiles WcstSummary::*field;
};
/// Every measure of WcstSummary, in the order tables list them.
std::span<const SummaryMeasure> summaryMeasures();

/// Tests for seeds first_seed .. first_seed + count - 1 on every core; the result does not
/// depend on the thread count.
Result<std::vector<TestRecord>> runTests(const TestOptions& options,
                                         std::uint64_t first_seed,
                                         std::size_t count,
                                         std::size_t threads,
                                         const ProgressCallback& progress = {});

/// The summary of `count` tests as runTests() would run them, and the records of the first
/// `kept`: memory holds a batch of tests and those records, however many tests run.
struct SummarisedTests {
  WcstSummary summary;
  std::vector<TestRecord> tests;  ///< the first `kept`, in seed order
};
Result<SummarisedTests> runAndSummariseTests(const TestOptions& options,
                                             std::uint64_t first_seed,
                                             std::size_t count,
                                             std::size_t threads,
                                             std::size_t kept,
                                             const ProgressCallback& progress = {});

}  // namespace hybridcat::eval::wcst
