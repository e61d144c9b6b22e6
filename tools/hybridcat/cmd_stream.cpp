// hybridcat stream: writes the objects of a sorting scenario as CSV, in the order one
// permutation of `hybridcat sort` presents them.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/core/provenance.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/io/stream_csv.h"
#include "scenario_flags.h"

namespace hybridcat::cli {
namespace {

struct StreamOptions {
  std::string variant = "exact";
  ScenarioFlags scenario;
  RuleChangeFlag rule_change;
  std::size_t permutation = 1;
  bool redraw = false;
  std::string output;
};

int runStreamCommand(const StreamOptions& o) {
  auto variant = fromString<eval::sorting::SortingVariant>(o.variant);
  if (!variant) return reportError(variant.error());
  auto scenario = o.scenario.resolve(*variant);
  if (!scenario) return reportError(scenario.error());
  if (o.redraw && o.permutation == 0) {
    return reportError({ErrorCode::InvalidArgument,
                        "--redraw: objects are drawn per order, so name one with --permutation"});
  }
  Rng multiset_rng = o.redraw
                         ? eval::sorting::redrawnMultisetRng(o.scenario.seed, o.permutation - 1)
                         : eval::sorting::multisetRng(o.scenario.seed);
  auto multiset = eval::sorting::makeSortingMultiset(*scenario, multiset_rng);
  if (!multiset) return reportError(multiset.error());
  ObjectStream stream = *multiset;
  if (o.permutation > 0) {
    Rng order = eval::sorting::orderRng(o.scenario.seed, o.permutation - 1);
    stream = eval::sorting::shuffled(*multiset, order);
  }
  auto change = o.rule_change.resolve(stream);
  if (!change) return reportError(change.error());
  if (*change) stream = eval::sorting::withRuleChange(std::move(stream), **change);
  // The stream reader skips comment lines before the header.
  const std::string provenance =
      provenanceComment(makeProvenance("hybridcat-stream", 1, {}, o.scenario.seed));
  if (o.output.empty() || o.output == "-") {
    std::cout << provenance << '\n';
    io::writeStreamCsv(std::cout, stream);
    return kExitOk;
  }
  std::ofstream out(o.output);
  out << provenance << '\n';
  if (out) io::writeStreamCsv(out, stream);
  if (!out.flush()) return reportError({ErrorCode::IoError, o.output + ": cannot write"});
  return kExitOk;
}

}  // namespace

void addStreamCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<StreamOptions>();
  auto* command = app.add_subcommand(
      "stream",
      "Write a sorting scenario's objects as CSV (header, one object per row; see "
      "docs/file_formats.md) for 'hybridcat sort --stream' or another learner");
  command
      ->add_option("--variant", o->variant,
                   "features: exact, uncertain (on a 0.05 grid), continuous or images")
      ->capture_default_str();
  addScenarioFlags(*command, o->scenario);
  addRuleChangeFlag(*command, o->rule_change);
  command
      ->add_option("--permutation", o->permutation,
                   "write the order of this run of 'hybridcat sort' (1 = the first); 0 writes "
                   "the multiset sorted by type")
      ->capture_default_str();
  command->add_flag("--redraw", o->redraw,
                    "the objects of that order as 'hybridcat sort --redraw' draws them");
  command->add_option("-o,--output", o->output, "output file; standard output by default");
  command->callback([o, &runner] { runner = [o] { return runStreamCommand(*o); }; });
}

}  // namespace hybridcat::cli
