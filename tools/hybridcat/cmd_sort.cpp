// hybridcat sort: the paper's example scenario (sections "Example scenario" and "Evaluation of
// the proposed framework"), or a stream of objects from a CSV file.

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/records_json.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/image_objects.h"
#include "hybridcat/eval/sorting/summary_json.h"
#include "hybridcat/eval/stream_run.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/provenance_json.h"
#include "hybridcat/io/stream_csv.h"
#include "hybridcat/knowledge/weights.h"
#include "learner_flags.h"
#include "scenario_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

struct SortOptions {
  std::string variant = "exact";
  ScenarioFlags scenario;
  RuleChangeFlag rule_change;
  double baseline_alpha = 0.25;
  double flip_rewards = 0.0;
  LearnerFlags learner;
  std::size_t permutations = 50;
  bool redraw = false;
  std::size_t threads = 0;
  std::string stream;
  bool json = false;
  bool csv = false;
  bool runs = false;
  bool trace = false;
  bool quiet = false;
  CLI::Option* permutations_option = nullptr;
};

std::string experienceText(const eval::FinalCategory& category, const ActionSet& actions) {
  std::string text;
  for (std::size_t a = 0; a < category.experiences.size(); ++a) {
    const auto e = category.experiences[a];
    if (e == knowledge::Experience::None) continue;
    if (!text.empty()) text += ", ";
    text += actions.name(a) + (e == knowledge::Experience::Positive   ? " +"
                               : e == knowledge::Experience::Negative ? " -"
                                                                      : " 0");
  }
  return text;
}

// "+" and "-" for the paper's rewards, the number for a graded one (D53).
std::string rewardText(double reward) {
  if (reward == 1.0) return "+";
  if (reward == -1.0) return "-";
  return formatNumber(reward, 2);
}

void printSummary(const eval::sorting::SortSummary& s, std::ostream& out) {
  TextTable table({"measure", "median", "p10", "p90"});
  auto row = [&](const char* name, const eval::Percentiles& p) {
    table.addRow({name, formatNumber(p.median), formatNumber(p.p10), formatNumber(p.p90)});
  };
  row("wrong actions", s.wrong_actions);
  row("steps to desired categories", s.steps_to_desired);
  row("lower bound", s.lower_bound);
  row("step of last wrong action", s.last_wrong_step);
  row("final categories", s.final_categories);
  row("world changes noticed", s.world_changes);
  if (s.miscolored_categories.count > 0) {
    row("categories of miscolored objects alone", s.miscolored_categories);
  }
  if (s.wrong_after_change.count > 0) {
    row("wrong actions before the rule change", s.wrong_before_change);
    row("wrong actions after it", s.wrong_after_change);
    row("objects to stable again", s.objects_to_stable);
  }
  if (s.baseline_wrong_actions.count > 0) {
    row("LinUCB baseline: wrong actions", s.baseline_wrong_actions);
  }
  if (s.baseline_wrong_after_change.count > 0) {
    row("LinUCB baseline: wrong after the change", s.baseline_wrong_after_change);
    row("LinUCB baseline: objects to stable", s.baseline_objects_to_stable);
  }
  table.print(out);
  out << "wrong actions by cause (mean per run):";
  for (std::size_t c = 0; c < eval::kWrongCauseCount; ++c) {
    out << (c ? ", " : " ") << eval::toString(static_cast<eval::WrongCause>(c)) << ' '
        << formatNumber(s.mean_wrong_by_cause[c], 2);
  }
  out << '\n';
  out << "desired categories reached in " << formatNumber(100.0 * s.reached_fraction) << "% of "
      << s.runs << " run" << (s.runs == 1 ? "" : "s") << '\n';
}

void printFinalKnowledge(const eval::RunRecord& run,
                         const ObjectStream& stream,
                         std::ostream& out) {
  TextTable table({"category", "objects", "members", "experiences"});
  for (const auto& category : run.categories) {
    std::string members;
    for (const auto& [type, count] : category.members) {
      members +=
          (members.empty() ? "" : ", ") + (type.empty() ? "?" : type) + " " + std::to_string(count);
    }
    table.addRow({std::to_string(category.id), std::to_string(category.objects), members,
                  experienceText(category, stream.actions)});
  }
  table.print(out);
  out << "weights:";
  const auto names = knowledge::weightNames(stream.schema);
  for (std::size_t i = 0; i < run.weights.size(); ++i) {
    out << ' ' << names[i] << ' ' << formatNumber(run.weights[i], 3);
  }
  out << '\n';
}

void printRuns(const std::vector<eval::RunRecord>& runs, std::ostream& out) {
  TextTable table({"run", "wrong", "steps to desired", "lower bound", "last wrong", "categories",
                   "world changes"});
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& m = runs[i].measures;
    table.addRow({std::to_string(i + 1), std::to_string(m.wrong_actions),
                  m.steps_to_desired ? std::to_string(*m.steps_to_desired) : "never",
                  std::to_string(m.lower_bound), std::to_string(m.last_wrong_step),
                  std::to_string(runs[i].categories.size()),
                  std::to_string(runs[i].world_changes)});
  }
  table.print(out);
}

void printTrace(const eval::RunRecord& run, const ActionSet& actions, std::ostream& out) {
  TextTable table({"step", "object", "category", "rule", "action", "reward", "similar",
                   "categories", "desired"});
  for (const auto& step : run.steps) {
    const auto& d = step.decision;
    std::string similar;
    if (d.analogy != knowledge::kNoCategory) {
      similar = std::to_string(d.analogy) + " (" + formatNumber(d.analogy_similarity, 3) + ")";
    }
    table.addRow({std::to_string(step.step), step.type,
                  std::to_string(d.category) + (d.new_category ? " new" : ""),
                  std::string(knowledge::toString(d.rule)), actions.name(d.action),
                  rewardText(step.reward) + (step.reward_flipped ? " (flipped)" : "") +
                      (step.world_changed ? " (world changed)" : ""),
                  similar, std::to_string(step.categories), step.desired ? "yes" : ""});
  }
  table.print(out);
}

// The table summarises the runs as they end and keeps the first run's record alone (--redraw
// draws each order's objects as it runs); --json, --csv and --runs list every run, whose records
// stay in memory until they are written. Measured with /usr/bin/time on runs of
// 100 objects: about 1 KB a run for --csv, 10 KB for --json, 250 KB for --json --trace.
constexpr std::size_t kMaxListedPermutations = 50'000;
constexpr std::size_t kMaxTracedPermutations = 5'000;

int runSort(const SortOptions& o) {
  const bool listed = o.json || o.csv || o.runs;
  if (o.json && o.trace) {
    if (auto refused = countBeyond(o.permutations, kMaxTracedPermutations, "--permutations",
                                   "orders listed with their steps by --json --trace",
                                   "since each is kept until it is written (about 250 KB "
                                   "each); run several with other --seed values")) {
      return reportError(*refused);
    }
  }
  if (listed) {
    if (auto refused = countBeyond(o.permutations, kMaxListedPermutations, "--permutations",
                                   "orders listed by --json, --csv or --runs",
                                   "since each is kept (about 10 KB a run in JSON); the table "
                                   "alone takes any number, or run several with other --seed "
                                   "values")) {
      return reportError(*refused);
    }
  }
  if (auto missing = missingPath(o.stream, "--stream", PathKind::File))
    return reportError(*missing);
  auto learner = o.learner.resolve();
  if (!learner) return reportError(learner.error());
  auto variant = fromString<eval::sorting::SortingVariant>(o.variant);
  if (!variant) return reportError(variant.error());

  eval::sorting::SortExperimentOptions experiment;
  experiment.permutations = o.permutations;
  experiment.seed = o.scenario.seed;
  experiment.learner = *learner;
  experiment.threads = o.threads;
  experiment.baseline = eval::baselines::LinUcbOptions{o.baseline_alpha};
  experiment.reward_flip_rate = o.flip_rewards;
  // The table shows the first run's knowledge (and with --trace its steps); only --trace needs
  // steps at all.
  if (!listed) experiment.kept_runs = 1;
  experiment.keep_steps = o.trace;

  ObjectStream multiset;
  std::string description;
  Result<eval::sorting::SortExperimentResult> result = Error{ErrorCode::InvalidArgument, ""};
  // Rendering and perceiving pictures makes even a few orders of the images variant slow.
  const bool images_variant = *variant == eval::sorting::SortingVariant::Images;
  Progress progress("sort", !o.quiet && (o.permutations >= 20 || images_variant));
  if (!o.stream.empty()) {
    auto stream = io::readStreamCsvFile(o.stream);
    if (!stream) return reportError(stream.error());
    if (stream->items.empty()) {
      return reportError({ErrorCode::InvalidInput, o.stream + ": the stream holds no objects"});
    }
    multiset = *stream;
    auto change = o.rule_change.resolve(multiset);
    if (!change) return reportError(change.error());
    experiment.rule_change = *change;
    description = o.stream + ", " + std::to_string(multiset.items.size()) + " objects";
    if (o.permutations_option->count() == 0) {
      // One run in the file's order, with the learner seed of the first permutation of
      // `hybridcat sort`, so a file written by `hybridcat stream` reproduces that run.
      const ObjectStream presented =
          change->has_value() ? eval::sorting::withRuleChange(multiset, **change) : multiset;
      auto run = eval::sorting::runOrder(presented, experiment,
                                         eval::sorting::learnerSeed(o.scenario.seed, 0));
      if (!run) return reportError(run.error());
      eval::sorting::SortExperimentResult single;
      single.runs.push_back(std::move(*run));
      single.summary = eval::sorting::summarise(single.runs);
      result = std::move(single);
    } else {
      description += " in " + std::to_string(o.permutations) + " random orders";
      result = eval::sorting::runPermutations(
          multiset, experiment, [&progress](std::size_t d, std::size_t t) { progress(d, t); });
    }
  } else {
    auto scenario = o.scenario.resolve(*variant);
    if (!scenario) return reportError(scenario.error());
    experiment.scenario = *scenario;
    experiment.redraw_objects = o.redraw;
    // Order 0's multiset names the rule change's types and describes the experiment; redrawn
    // orders draw theirs as they run.
    if (images_variant && !o.quiet) {
      std::fprintf(stderr, "sort: rendering and perceiving %zu pictures\n", scenario->objects);
    }
    auto first = eval::sorting::drawMultiset(experiment, 0, o.threads);
    if (!first) return reportError(first.error());
    multiset = std::move(*first);
    auto change = o.rule_change.resolve(multiset);
    if (!change) return reportError(change.error());
    experiment.rule_change = *change;
    description = (o.scenario.family == "sorting" ? "" : "family " + o.scenario.family + ", ") +
                  "variant " + o.variant + ", " + describeMultiset(multiset) + " in " +
                  std::to_string(o.permutations) + " random orders";
    if (o.redraw) description += ", drawn anew for every order";
    std::atomic<std::size_t> misread =
        images_variant ? eval::sorting::misperceivedCount(multiset) : 0;
    auto on_progress = [&progress](std::size_t d, std::size_t t) { progress(d, t); };
    if (o.redraw) {
      result = eval::sorting::runPermutations(
          [&](std::size_t order) -> Result<ObjectStream> {
            if (order == 0) return multiset;
            auto drawn = eval::sorting::drawMultiset(experiment, order, 1);
            if (drawn && images_variant) misread += eval::sorting::misperceivedCount(*drawn);
            return drawn;
          },
          experiment, on_progress);
    } else {
      result = eval::sorting::runPermutations(multiset, experiment, on_progress);
    }
    if (images_variant) {
      description +=
          "; perception misread the color or shape of " + std::to_string(misread.load()) +
          (o.redraw ? " of the " + std::to_string(o.permutations * scenario->objects) + " pictures"
                    : " of them");
      const PerceptionFlags& perception = o.scenario.perception;
      if (!perception.models.empty()) description += ", with the models of " + perception.models;
      if (perception.mode != PerceptionFlags{}.mode) {
        description += ", " + perception.mode + " segmentation";
      }
    }
  }
  if (!result) return reportError(result.error());
  if (experiment.rule_change) {
    std::string change = eval::sorting::toString(*experiment.rule_change, multiset.actions);
    change.replace(change.find(':'), 1, ": ");
    description += ", rules changing at object " + change;
  }
  if (o.flip_rewards > 0.0) {
    description += ", " + formatNumber(100.0 * o.flip_rewards, 1) + "% of rewards flipped";
  }
  if (o.scenario.second_best > 0.0) {
    description +=
        ", each object's second-best action rewarded " + formatNumber(o.scenario.second_best, 2);
  }

  if (o.json) {
    nlohmann::json out = eval::sorting::sortDocument(*result, multiset, experiment, o.trace);
    out["provenance"] = io::provenanceToJson(
        makeProvenance("hybridcat-sort", 1, o.learner.describe(), o.scenario.seed));
    out["input"] = description;
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  if (o.csv) {
    std::cout << provenanceComment(makeProvenance("hybridcat-sort-runs", 1, o.learner.describe(),
                                                  o.scenario.seed))
              << '\n';
    eval::writeRunsCsv(result->runs, std::cout);
    return kExitOk;
  }
  std::cout << "hybridcat sort: " << description << ", seed " << o.scenario.seed << '\n'
            << "learner: " << o.learner.config << " (" << describeOptions(*learner) << ")\n\n";
  printSummary(result->summary, std::cout);
  if (o.runs) {
    std::cout << '\n';
    printRuns(result->runs, std::cout);
  }
  if (o.trace) {
    std::cout << "\nsteps of run 1:\n";
    printTrace(result->runs.front(), multiset.actions, std::cout);
  }
  std::cout << "\nfinal knowledge of run 1:\n";
  printFinalKnowledge(result->runs.front(), multiset, std::cout);
  return kExitOk;
}

}  // namespace

void addSortCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<SortOptions>();
  auto* command = app.add_subcommand(
      "sort",
      "Run the paper's sorting scenario (apples and blocks into fruit basket, toy box, rubbish "
      "bin) from an empty learner, or a stream of objects from a CSV file, and report how fast "
      "the desired categories form");
  command
      ->add_option("--variant", o->variant,
                   "features: exact, uncertain (on a 0.05 grid), continuous or images")
      ->capture_default_str();
  addScenarioFlags(*command, o->scenario);
  addRuleChangeFlag(*command, o->rule_change);
  command
      ->add_option("--baseline-alpha", o->baseline_alpha,
                   "confidence width of the LinUCB baseline run on the same orders")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--flip-rewards", o->flip_rewards,
                   "share of rewards an inconsistent supervisor gives the wrong way round, at "
                   "random steps (the same for the learner and the baseline); wrong actions "
                   "are counted against the true map")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  o->permutations_option =
      command->add_option("--permutations", o->permutations, "random orders of the objects")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  auto* redraw =
      command->add_flag("--redraw", o->redraw,
                        "draw the objects anew for every order (uncertain: new noise; images: new "
                        "pictures), as a robot sees each object anew; without it every order "
                        "presents the same objects");
  command->add_option("--threads", o->threads, "worker threads, 0 for every core")
      ->capture_default_str();
  command
      ->add_option("--stream", o->stream,
                   "run on the objects of this CSV file (see docs/file_formats.md) instead; "
                   "one run in file order unless --permutations is given")
      ->excludes(redraw);
  addLearnerFlags(*command, o->learner);
  auto* json = command->add_flag("--json", o->json, "print the summary and every run as JSON");
  command->add_flag("--csv", o->csv, "print one CSV row per run")->excludes(json);
  command->add_flag("--runs", o->runs, "also print a table of every run");
  command->add_flag("--trace", o->trace,
                    "also print every step of the first run (with --json: of every run)");
  command->add_flag("--quiet", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runSort(*o); }; });
}

}  // namespace hybridcat::cli
