// hybridcat: learn object categories and actions online from a supervisor's rewards.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hybridcat " + std::string(hybridcat::kVersion) +
      ": online object categories and actions from rewards (Steinert, Hoefinghoff, Pauli)"};
  app.set_version_flag("--version", std::string(hybridcat::kVersion));
  app.require_subcommand(1);

  hybridcat::cli::Runner runner;
  hybridcat::cli::addSortCommand(app, runner);
  hybridcat::cli::addStreamCommand(app, runner);
  hybridcat::cli::addSweepCommand(app, runner);
  hybridcat::cli::addWcstCommand(app, runner);
  hybridcat::cli::addSessionCommand(app, runner);
  hybridcat::cli::addKbCommand(app, runner);
  hybridcat::cli::addReplayCommand(app, runner);
  hybridcat::cli::addParamsCommand(app, runner);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return runner ? runner() : hybridcat::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "hybridcat: internal error: " << e.what() << '\n';
    return hybridcat::cli::kExitFailure;
  }
}
