// hybridcat sweep: the paper's parameter-sensitivity study (section "Evaluation of the proposed
// framework", figure "System performance for different parameter combinations").

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <tuple>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/sorting/sweep.h"
#include "learner_flags.h"
#include "scenario_flags.h"
#include "sweep_plot.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

struct SweepCommandOptions {
  std::string theta_mc = "0:1:0.05";
  std::string delta_aw = "0:0.3:0.025";
  std::string variants = "exact,uncertain,continuous,images";
  ScenarioFlags scenario;
  LearnerFlags learner;
  std::size_t permutations = 20;
  std::size_t threads = 0;
  std::string out;
  bool quiet = false;
};

Result<std::vector<double>> parseRange(const std::string& flag, const std::string& text) {
  std::vector<double> parts;
  std::stringstream in(text);
  std::string field;
  while (std::getline(in, field, ':')) {
    try {
      parts.push_back(std::stod(field));
    } catch (const std::exception&) {
      return Error{ErrorCode::InvalidArgument, flag + ": '" + field + "' is not a number"};
    }
  }
  if (parts.size() == 1) return parts;
  if (parts.size() != 3 || !(parts[2] > 0.0) || parts[1] < parts[0]) {
    return Error{ErrorCode::InvalidArgument,
                 flag + ": expected first:last:step with step > 0, or one value"};
  }
  return eval::sorting::SweepOptions::range(parts[0], parts[1], parts[2]);
}

int runSweepCommand(const SweepCommandOptions& o) {
  eval::sorting::SweepOptions options;
  auto theta = parseRange("--theta-mc", o.theta_mc);
  if (!theta) return reportError(theta.error());
  auto delta = parseRange("--delta-aw", o.delta_aw);
  if (!delta) return reportError(delta.error());
  options.theta_mc = *theta;
  options.delta_aw = *delta;
  options.variants.clear();
  std::stringstream in(o.variants);
  std::string name;
  while (std::getline(in, name, ',')) {
    auto variant = fromString<eval::sorting::SortingVariant>(name);
    if (!variant) return reportError(variant.error());
    options.variants.push_back(*variant);
  }
  auto learner = o.learner.resolve();
  if (!learner) return reportError(learner.error());
  auto scenario = o.scenario.resolve(eval::sorting::SortingVariant::Exact);
  if (!scenario) return reportError(scenario.error());
  options.base.learner = *learner;
  options.base.scenario = *scenario;
  options.base.permutations = o.permutations;
  options.base.seed = o.scenario.seed;
  options.base.threads = o.threads;
  options.base.keep_steps = false;

  if (auto error = createOutputDirectory(o.out)) return reportError(*error);
  Progress progress("sweep runs", !o.quiet);
  auto cells = eval::sorting::runSweep(
      options, [&progress](std::size_t d, std::size_t t) { progress(d, t); });
  if (!cells) return reportError(cells.error());
  const Provenance provenance =
      makeProvenance("hybridcat-sweep", 1, o.learner.describe(), o.scenario.seed);
  if (auto status = writeSweepOutputs(o.out, options, *cells, provenance); !status) {
    return reportError(status.error());
  }

  // A readable digest: per variant, how much of the grid works and the best cells.
  const std::size_t per_variant = options.theta_mc.size() * options.delta_aw.size();
  std::cout << "hybridcat sweep: " << options.theta_mc.size() << " theta_mc x "
            << options.delta_aw.size() << " delta_aw, " << o.permutations
            << " orders per cell, learner " << o.learner.config << " (" << describeOptions(*learner)
            << ")\n\n";
  TextTable table({"variant", "cells reaching in 90% of orders", "best theta_mc", "best delta_aw",
                   "reached", "median steps", "median wrong", "LinUCB wrong"});
  for (std::size_t v = 0; v < options.variants.size(); ++v) {
    std::size_t reaching = 0;
    const eval::sorting::SweepCell* best = nullptr;
    for (std::size_t i = 0; i < per_variant; ++i) {
      const auto& cell = (*cells)[v * per_variant + i];
      reaching += cell.summary.reached_fraction >= eval::sorting::kGoodReachedFraction;
      // Best: most often reached, then fewest wrong actions, then fastest.
      auto key = [](const eval::sorting::SweepCell& c) {
        return std::tuple(-c.summary.reached_fraction, c.summary.wrong_actions.median,
                          c.summary.steps_to_desired.median);
      };
      if (!best || key(cell) < key(*best)) best = &cell;
    }
    table.addRow({std::string(eval::sorting::toString(options.variants[v])),
                  std::to_string(reaching) + " of " + std::to_string(per_variant),
                  best ? formatNumber(best->theta_mc, 3) : "-",
                  best ? formatNumber(best->delta_aw, 3) : "-",
                  best ? formatNumber(100.0 * best->summary.reached_fraction) + "%" : "-",
                  best ? formatNumber(best->summary.steps_to_desired.median) : "-",
                  best ? formatNumber(best->summary.wrong_actions.median) : "-",
                  best && best->summary.baseline_wrong_actions.count > 0
                      ? formatNumber(best->summary.baseline_wrong_actions.median)
                      : "-"});
  }
  table.print(std::cout);
  const auto good = eval::sorting::goodInEveryVariant(*cells, options.variants.size());
  std::cout << "\ncells good in every variant: " << std::count(good.begin(), good.end(), true)
            << " of " << per_variant << "\nwrote " << o.out << "/sweep.csv, sweep.png, sweep.svg\n";
  return kExitOk;
}

}  // namespace

void addSweepCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<SweepCommandOptions>();
  auto* command = app.add_subcommand(
      "sweep",
      "The paper's parameter-sensitivity study: sort runs over a theta_mc x delta_aw grid, "
      "written as DIR/sweep.csv and drawn as DIR/sweep.png and DIR/sweep.svg");
  command->add_option("--out", o->out, "output directory")->required();
  command->add_option("--theta-mc", o->theta_mc, "grid first:last:step (or one value)")
      ->capture_default_str();
  command->add_option("--delta-aw", o->delta_aw, "grid first:last:step (or one value)")
      ->capture_default_str();
  command->add_option("--variants", o->variants, "comma-separated variants")->capture_default_str();
  command->add_option("--permutations", o->permutations, "random orders per cell")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--threads", o->threads, "worker threads, 0 for every core")
      ->capture_default_str();
  addScenarioFlags(*command, o->scenario);
  addLearnerFlags(*command, o->learner);
  command->add_flag("--quiet", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runSweepCommand(*o); }; });
}

}  // namespace hybridcat::cli
