#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace hybridcat::cli {

/// What main() runs once the command line is parsed: the chosen subcommand's run().
using Runner = std::function<int()>;

/// Each subcommand registers itself and its options on `app` and, when chosen, sets `runner`.
void addParamsCommand(CLI::App& app, Runner& runner);
void addSortCommand(CLI::App& app, Runner& runner);
void addStreamCommand(CLI::App& app, Runner& runner);
void addSweepCommand(CLI::App& app, Runner& runner);
void addTransferCommand(CLI::App& app, Runner& runner);
void addWcstCommand(CLI::App& app, Runner& runner);
void addSessionCommand(CLI::App& app, Runner& runner);
void addServeCommand(CLI::App& app, Runner& runner);
void addKbCommand(CLI::App& app, Runner& runner);
void addReplayCommand(CLI::App& app, Runner& runner);
void addRenderCommand(CLI::App& app, Runner& runner);
void addTrainCommand(CLI::App& app, Runner& runner);
void addClassifyCommand(CLI::App& app, Runner& runner);
void addPerceptionEvalCommand(CLI::App& app, Runner& runner);
void addSceneEvalCommand(CLI::App& app, Runner& runner);

}  // namespace hybridcat::cli
