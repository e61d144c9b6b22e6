// hybridcat replay: re-runs a store's episodes into a fresh learner, optionally with other
// options, and reports where its own decisions differ ("what if theta_mc had been 0.5?").

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/io/knowledge_store.h"
#include "learner_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

using namespace knowledge;

struct ReplayOptions {
  std::string kb;
  std::string task;
  std::vector<std::string> overrides;
  std::string config;
  bool json = false;
};

int runReplay(const ReplayOptions& o) {
  if (auto missing = missingPath(o.kb, "kb", PathKind::File)) return reportError(*missing);
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  // Episodes up to an import were learnt by other knowledge; replay what followed it.
  LearnerState initial = store->baseState();
  if (!o.config.empty()) {
    auto preset = LearnerOptions::preset(o.config);
    if (!preset) return reportError(preset.error());
    initial.options = *preset;
  }
  if (auto status = knowledge::applyAssignments(initial.options, o.overrides); !status) {
    return reportError(status.error());
  }
  auto learner = Learner::fromState(initial);
  if (!learner) return reportError(learner.error());

  // One episode at a time, so a long log needs no more memory than a short one.
  std::size_t replayed = 0, differ = 0, would_be_wrong = 0, would_be_right = 0;
  TextTable table({"episode", "logged action", "replayed action", "replayed rule", "correct"});
  auto replay = [&](const io::Episode& e) -> Status {
    auto d = io::replayEpisode(*learner, e);
    if (!d) return d.error();
    ++replayed;
    if (d->action == e.decision.action) return Ok{};
    ++differ;
    std::string correct = "?";
    if (e.correct_action) {
      correct = learner->actions().name(*e.correct_action);
      would_be_right += d->action == *e.correct_action;
      would_be_wrong += d->action != *e.correct_action;
    }
    table.addRow({std::to_string(e.id), learner->actions().name(e.decision.action),
                  learner->actions().name(d->action), std::string(toString(d->rule)), correct});
    return Ok{};
  };
  if (auto status = store->forEachEpisode(store->baseEpisode(), replay); !status) {
    return reportError(status.error());
  }
  auto tasks = store->tasks();
  if (!tasks) return reportError(tasks.error());
  const std::string which = tasks->size() > 1 ? " (task " + store->task() + ")" : "";
  std::cout << "replayed " << replayed << " episodes of " << o.kb << which << " with "
            << describeOptions(initial.options) << "\n(each episode performs the logged action "
            << "and gets the logged reward, so the knowledge follows the log)\n";
  std::cout << differ << " decisions differ from the log";
  if (would_be_right + would_be_wrong > 0) {
    std::cout << "; of those with a known correct action, the replayed choice would have been "
              << "right " << would_be_right << " times and wrong " << would_be_wrong << " times";
  }
  std::cout << "\n";
  if (differ > 0) {
    std::cout << '\n';
    table.print(std::cout);
  }
  std::cout << "\nfinal categories: " << learner->categoryCount()
            << " (logged run: " << store->currentState().categories.size() << ")\n";
  return kExitOk;
}

}  // namespace

void addReplayCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<ReplayOptions>();
  auto* command = app.add_subcommand(
      "replay",
      "Re-run a store's logged episodes into a fresh learner, optionally with other options, and "
      "report where its decisions differ");
  command->add_option("kb", o->kb, "the knowledge store (SQLite)")->required();
  command->add_option("--task", o->task, "the file's task to replay (default: its first)");
  command->add_option("--config", o->config,
                      "start from this configuration instead of the store's");
  command->add_option("--set", o->overrides, "override one option, name=value (repeatable)");
  command->callback([o, &runner] { runner = [o] { return runReplay(*o); }; });
}

}  // namespace hybridcat::cli
