// hybridcat wcst: the Wisconsin Card Sorting Test (paper: section "Wisconsin Card Sorting
// Test"), scored like the clinical test, for the learner and reference agents.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/wcst/card_test.h"
#include "hybridcat/eval/wcst/card_test_json.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/provenance_json.h"
#include "learner_flags.h"
#include "text_table.h"
#include "wcst_plot.h"

namespace hybridcat::cli {
namespace {

using namespace eval::wcst;

struct WcstOptions {
  std::string protocol = "paper";
  std::string agent = "learner";
  std::string key_cards = "shown";
  LearnerFlags learner{.config = "relearning", .overrides = {}};  // the rule changes
  std::size_t seeds = 100;
  std::uint64_t first_seed = 1;
  std::size_t cap = 0;
  std::size_t threads = 0;
  std::string plot;
  bool json = false;
  bool csv = false;
  bool trace = false;
  bool quiet = false;
};

void printTrace(const TestRecord& test, std::ostream& out) {
  TextTable table(
      {"card", "shown", "rule", "pile", "correct", "perseverative", "change noticed", "weights"});
  for (std::size_t t = 0; t < test.trials.size(); ++t) {
    const Trial& trial = test.trials[t];
    std::string weights;
    if (t < test.weights.size()) {
      for (double w : test.weights[t]) {
        if (!weights.empty()) weights += ' ';
        weights += formatNumber(w, 2);
      }
    }
    table.addRow({std::to_string(t + 1), describe(trial.card), std::string(toString(trial.rule)),
                  std::to_string(trial.pile + 1), trial.correct ? "yes" : "no",
                  test.score.perseverative[t] ? "yes" : "",
                  t < test.noticed_change.size() && test.noticed_change[t] ? "yes" : "", weights});
  }
  table.print(out);
}

// The agent, protocol and key cards, and for the learner its configuration.
std::string configuration(const WcstOptions& o) {
  std::string text = "agent " + o.agent + ", protocol " + o.protocol;
  if (o.agent == "learner")
    text.append(", key cards ")
        .append(o.key_cards)
        .append(", learner ")
        .append(o.learner.describe());
  return text;
}

// The table summarises the tests as they end; --json and --csv list every test, whose
// records stay in memory until they are written (about 0.5 KB a test, measured with
// /usr/bin/time): 2,000,000 tests need about a gigabyte.
constexpr std::size_t kMaxListedTests = 2'000'000;

int runWcst(const WcstOptions& o) {
  const bool listed = o.json || o.csv;
  if (auto refused = listed ? countBeyond(o.seeds, kMaxListedTests, "--seeds",
                                          "tests listed by --json or --csv",
                                          "since each is kept until it is written (about 0.5 KB "
                                          "each); the table alone takes any number, or run "
                                          "several with --first-seed")
                            : std::nullopt) {
    return reportError(*refused);
  }
  TestOptions options;
  auto protocol = Protocol::byName(o.protocol);
  if (!protocol) return reportError(protocol.error());
  options.protocol = *protocol;
  if (o.cap > 0) options.protocol.card_cap = o.cap;
  auto agent = fromString<AgentKind>(o.agent);
  if (!agent) return reportError(agent.error());
  options.agent = *agent;
  auto key_cards = fromString<KeyCards>(o.key_cards);
  if (!key_cards) return reportError(key_cards.error());
  options.key_cards = *key_cards;
  auto learner = o.learner.resolve();
  if (!learner) return reportError(learner.error());
  options.learner = *learner;
  options.keep_trials = false;

  if (!o.plot.empty()) {
    if (auto error = createOutputDirectory(o.plot)) return reportError(*error);
  }
  Progress progress("wcst", !o.quiet && o.seeds >= 20);
  auto run = eval::wcst::runAndSummariseTests(
      options, o.first_seed, o.seeds, o.threads, listed ? o.seeds : 0,
      [&progress](std::size_t d, std::size_t t) { progress(d, t); });
  if (!run) return reportError(run.error());
  const WcstSummary& summary = run->summary;
  const std::vector<TestRecord>& tests = run->tests;  // all with --json or --csv, else none

  // The first test again with its trials, for the trace and the plots.
  std::optional<TestRecord> first;
  if (o.trace || !o.plot.empty()) {
    TestOptions detailed = options;
    detailed.keep_trials = true;
    auto record = runTest(detailed, o.first_seed);
    if (!record) return reportError(record.error());
    first = std::move(*record);
  }
  if (!o.plot.empty()) {
    if (options.agent != AgentKind::Learner) {
      return reportError({ErrorCode::InvalidArgument,
                          "--plot draws the learner's weights; "
                          "use it with --agent learner"});
    }
    if (auto status = writeWcstPlots(o.plot, *first); !status) return reportError(status.error());
  }

  if (o.json) {
    nlohmann::json out = eval::wcst::cardTestDocument(options, o.protocol, tests, true);
    out["provenance"] =
        io::provenanceToJson(makeProvenance("hybridcat-wcst", 1, configuration(o), o.first_seed));
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  if (o.csv) {
    std::cout << provenanceComment(
                     makeProvenance("hybridcat-wcst-tests", 1, configuration(o), o.first_seed))
              << '\n';
    eval::wcst::writeTestsCsv(tests, std::cout);
    return kExitOk;
  }
  std::cout << "hybridcat wcst: protocol " << o.protocol << " (" << options.protocol.run_length
            << " in a row per category, " << options.protocol.categories << " categories, at most "
            << options.protocol.maxCards() << " cards), agent " << o.agent << ", " << o.seeds
            << " tests from seed " << o.first_seed << '\n';
  if (options.agent == AgentKind::Learner) {
    std::cout << "learner: " << o.learner.config << " (" << describeOptions(*learner)
              << "), key cards " << o.key_cards << '\n';
  }
  std::cout << '\n';
  TextTable table({"measure", "median", "p10", "p90"});
  for (const auto& m : eval::wcst::summaryMeasures()) {
    if (options.agent != AgentKind::Learner && std::string(m.name) == "final_categories") continue;
    const auto& p = summary.*(m.field);
    std::string name = m.name;
    std::replace(name.begin(), name.end(), '_', ' ');
    table.addRow({name, formatNumber(p.median), formatNumber(p.p10), formatNumber(p.p90)});
  }
  table.print(std::cout);
  std::cout << "completed " << formatNumber(100.0 * summary.completed_fraction) << "% of "
            << summary.tests << " tests within the cap\n";
  if (options.agent == AgentKind::Learner) {
    std::cout << "the completed rule's feature had the highest feature weight at "
              << formatNumber(100.0 * summary.rule_weight_highest_fraction)
              << "% of rule changes (chance: 33%)\n";
  }
  if (o.trace) {
    std::cout << "\ntrials of the test with seed " << o.first_seed << ":\n";
    printTrace(*first, std::cout);
  }
  if (!o.plot.empty()) {
    std::cout << "\nwrote " << o.plot << "/wcst_weights.png, wcst_weights.svg, wcst_errors.png, "
              << "wcst_errors.svg\n";
  }
  return kExitOk;
}

}  // namespace

void addWcstCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<WcstOptions>();
  auto* command = app.add_subcommand(
      "wcst",
      "Run the Wisconsin Card Sorting Test: the paper's protocol (Berg's 60 cards, five in a "
      "row, nine categories) or the 128-card clinical one, scored with the standard measures");
  command->add_option("--protocol", o->protocol, "paper or standard")->capture_default_str();
  command->add_option("--agent", o->agent, "learner, random or ideal")->capture_default_str();
  command
      ->add_option("--key-cards", o->key_cards,
                   "shown: the learner is shown the key cards, as a person sees them; hidden: "
                   "it must find out what each pile is for")
      ->capture_default_str();
  command->add_option("--seeds", o->seeds, "number of tests")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--first-seed", o->first_seed, "seed of the first test")
      ->check(within64Bits())
      ->capture_default_str();
  command->add_option("--cap", o->cap,
                      "cards after which a test ends unfinished (default: 1000 for paper, 128 "
                      "for standard)");
  command->add_option("--threads", o->threads, "worker threads, 0 for every core")
      ->capture_default_str();
  addLearnerFlags(*command, o->learner);
  command->add_option("--plot", o->plot,
                      "draw the first test's weights and errors per category into this folder");
  auto* json = command->add_flag("--json", o->json, "print the summary and every test as JSON");
  command->add_flag("--csv", o->csv, "print one CSV row per test")->excludes(json);
  command->add_flag("--trace", o->trace, "also print every trial of the first test");
  command->add_flag("--quiet", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runWcst(*o); }; });
}

}  // namespace hybridcat::cli
