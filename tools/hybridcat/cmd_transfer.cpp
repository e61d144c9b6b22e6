// hybridcat transfer: a second task on the sorting scenario's objects, learned once from the
// categories the first task formed and once from nothing (docs/results.md, "Two tasks on the
// same objects").

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/sorting/transfer.h"
#include "hybridcat/io/provenance_json.h"
#include "learner_flags.h"
#include "scenario_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

struct TransferOptions {
  std::string variant = "exact";
  ScenarioFlags scenario;
  std::vector<std::string> tasks;
  std::string categories = "combinations";
  std::string weights = "reset";
  double baseline_alpha = 0.25;
  LearnerFlags learner;
  std::size_t permutations = 50;
  bool redraw = false;
  std::size_t threads = 0;
  bool json = false;
  bool quiet = false;
};

nlohmann::json percentilesJson(const eval::Percentiles& p) {
  return {{"median", p.median}, {"p10", p.p10}, {"p90", p.p90}};
}

nlohmann::json summaryJson(const eval::sorting::TransferSummary& s) {
  nlohmann::json out{
      {"runs", s.runs},
      {"first_task_wrong_actions", percentilesJson(s.first_wrong)},
      {"transferred_wrong_actions", percentilesJson(s.transferred_wrong)},
      {"from_scratch_wrong_actions", percentilesJson(s.scratch_wrong)},
      {"gain", percentilesJson(s.gain)},
      {"mean_gain",
       {{"mean", s.mean_gain.mean}, {"low", s.mean_gain.low}, {"high", s.mean_gain.high}}},
      {"transfer_better", s.transfer_better},
      {"equal", s.equal},
      {"transfer_worse", s.transfer_worse},
      {"transferred_reached_fraction", s.transferred_reached},
      {"from_scratch_reached_fraction", s.scratch_reached},
      {"categories_transferred", percentilesJson(s.categories_transferred)}};
  if (s.baseline_wrong.count > 0) {
    out["baseline_wrong_actions"] = percentilesJson(s.baseline_wrong);
  }
  return out;
}

int runTransfer(const TransferOptions& o) {
  auto learner = o.learner.resolve();
  if (!learner) return reportError(learner.error());
  auto variant = fromString<eval::sorting::SortingVariant>(o.variant);
  if (!variant) return reportError(variant.error());
  auto weights = fromString<knowledge::TransferWeights>(o.weights);
  if (!weights) return reportError(weights.error());
  auto categories = fromString<knowledge::TransferCategories>(o.categories);
  if (!categories) return reportError(categories.error());
  auto scenario = o.scenario.resolve(*variant);
  if (!scenario) return reportError(scenario.error());
  auto family = eval::sorting::findTaskFamily(scenario->family);
  if (!family) return reportError(family.error());

  std::vector<eval::sorting::HandOverTask> tasks;
  for (const std::string& text : o.tasks) {
    auto task = eval::sorting::parseHandOverTask(text, *family);
    if (!task) return reportError(task.error());
    tasks.push_back(*task);
  }
  if (tasks.empty()) tasks = eval::sorting::handOverTasks(*family);

  eval::sorting::TransferExperimentOptions experiment;
  experiment.first.scenario = *scenario;
  experiment.first.permutations = o.permutations;
  experiment.first.seed = o.scenario.seed;
  experiment.first.learner = *learner;
  experiment.first.threads = o.threads;
  experiment.first.redraw_objects = o.redraw;
  experiment.first.baseline = eval::baselines::LinUcbOptions{o.baseline_alpha};
  experiment.transfer = {*categories, *weights};

  std::vector<eval::sorting::TransferSummary> summaries;
  for (const auto& task : tasks) {
    experiment.second = task;
    Progress progress("transfer " + eval::sorting::toString(task),
                      !o.quiet && o.permutations >= 20);
    auto result = eval::sorting::runTransferExperiment(
        experiment, [&progress](std::size_t d, std::size_t t) { progress(d, t); });
    if (!result) return reportError(result.error());
    summaries.push_back(result->summary);
  }

  const std::string description =
      "family " + family->name + ", variant " + o.variant + ", " +
      std::to_string(scenario->objects) + " objects in " + std::to_string(o.permutations) +
      " orders" + (o.redraw ? " (drawn anew for every order)" : "") + ", seed " +
      std::to_string(o.scenario.seed) + "; second task: hand over the objects of one " +
      "characteristic, leave the others; categories " + o.categories + ", weights " + o.weights;
  if (o.json) {
    nlohmann::json out;
    out["provenance"] = io::provenanceToJson(
        makeProvenance("hybridcat-transfer", 1, o.learner.describe(), o.scenario.seed));
    out["input"] = description;
    out["tasks"] = nlohmann::json::array();
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      nlohmann::json entry = summaryJson(summaries[i]);
      entry["hand_over"] = eval::sorting::toString(tasks[i]);
      out["tasks"].push_back(entry);
    }
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  std::cout << "hybridcat transfer: " << description << '\n'
            << "learner: " << o.learner.config << " (" << describeOptions(*learner) << ")\n\n";
  TextTable table({"hand over", "first task", "transferred", "from scratch", "LinUCB", "gain",
                   "mean gain (95%)", "better/equal/worse", "reached (transferred, scratch)"});
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& s = summaries[i];
    table.addRow({eval::sorting::toString(tasks[i]), formatNumber(s.first_wrong.median),
                  formatNumber(s.transferred_wrong.median), formatNumber(s.scratch_wrong.median),
                  s.baseline_wrong.count > 0 ? formatNumber(s.baseline_wrong.median) : "",
                  formatNumber(s.gain.median),
                  formatNumber(s.mean_gain.mean, 2) + " (" + formatNumber(s.mean_gain.low, 2) +
                      ", " + formatNumber(s.mean_gain.high, 2) + ")",
                  std::to_string(s.transfer_better) + "/" + std::to_string(s.equal) + "/" +
                      std::to_string(s.transfer_worse),
                  formatNumber(100.0 * s.transferred_reached) + "%, " +
                      formatNumber(100.0 * s.scratch_reached) + "%"});
  }
  table.print(std::cout);
  std::cout << "medians of wrong actions over the orders; gain: the median per order of the "
               "from-scratch run's wrong actions minus the transferred run's, and its mean with a "
               "95% interval; better/equal/worse: orders in which transfer made fewer, as many, "
               "more\n";
  return kExitOk;
}

}  // namespace

void addTransferCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<TransferOptions>();
  auto* command = app.add_subcommand(
      "transfer",
      "Learn the sorting scenario (or another task family), then a second task on the same "
      "objects (hand over the objects of one characteristic, leave the others), once starting "
      "from the categories the first task formed and once from nothing, and compare the second "
      "task's wrong actions");
  command->add_option("--variant", o->variant, "features: exact, uncertain or continuous")
      ->capture_default_str();
  addScenarioFlags(*command, o->scenario);
  command->add_option("--hand-over", o->tasks,
                      "the second task, FEATURE=CHARACTERISTIC (e.g. color=red); repeatable; "
                      "default: every characteristic some but not all of the family's types show");
  command
      ->add_option("--categories", o->categories,
                   "which categories the second task starts from: as-formed (the first task's) or "
                   "combinations (each combination of vectors their objects showed)")
      ->capture_default_str();
  command
      ->add_option("--weights", o->weights,
                   "what the second task takes of the first's feature weights: reset or keep")
      ->capture_default_str();
  command
      ->add_option("--baseline-alpha", o->baseline_alpha,
                   "confidence width of the LinUCB baseline run on the second task's orders")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--permutations", o->permutations, "random orders of the objects")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_flag("--redraw", o->redraw, "draw the objects anew for every order");
  command->add_option("--threads", o->threads, "worker threads, 0 for every core")
      ->capture_default_str();
  addLearnerFlags(*command, o->learner);
  command->add_flag("--json", o->json, "print the summaries as JSON");
  command->add_flag("--quiet", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runTransfer(*o); }; });
}

}  // namespace hybridcat::cli
