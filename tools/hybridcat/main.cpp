// hybridcat: learn object categories and actions online from a supervisor's rewards.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/version.h"

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Image work allocates and frees frame-sized buffers all the time. Above glibc's mmap
  // threshold each one is a fresh mapping whose page faults cost more than the pixels'
  // arithmetic (rendering a 640x480 scene: 52 ms instead of 12), so keep them on the heap.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  CLI::App app{
      "hybridcat " + std::string(hybridcat::kVersion) +
      ": online object categories and actions from rewards (Steinert, Hoefinghoff, Pauli)"};
  app.set_version_flag("--version", std::string(hybridcat::kVersion));
  app.require_subcommand(1);

  hybridcat::cli::Runner runner;
  hybridcat::cli::addSortCommand(app, runner);
  hybridcat::cli::addStreamCommand(app, runner);
  hybridcat::cli::addSweepCommand(app, runner);
  hybridcat::cli::addTransferCommand(app, runner);
  hybridcat::cli::addWcstCommand(app, runner);
  hybridcat::cli::addSessionCommand(app, runner);
  hybridcat::cli::addServeCommand(app, runner);
  hybridcat::cli::addKbCommand(app, runner);
  hybridcat::cli::addReplayCommand(app, runner);
  hybridcat::cli::addParamsCommand(app, runner);
  hybridcat::cli::addRenderCommand(app, runner);
  hybridcat::cli::addTrainCommand(app, runner);
  hybridcat::cli::addClassifyCommand(app, runner);
  hybridcat::cli::addPerceptionEvalCommand(app, runner);
  hybridcat::cli::addSceneEvalCommand(app, runner);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help) and has codes of its own for each kind of parse
    // error; the tool promises one code for every bad option.
    return app.exit(e) == 0 ? hybridcat::cli::kExitOk : hybridcat::cli::kExitUsage;
  }
  try {
    const int code = runner ? runner() : hybridcat::cli::kExitUsage;
    // Output that never arrived (a full disk, a closed pipe, /dev/full) is a failed command,
    // whatever the command itself managed.
    if (!std::cout.flush() && code == hybridcat::cli::kExitOk) {
      std::cerr << "hybridcat: standard output: cannot write (disk full, or the pipe closed)\n";
      return hybridcat::cli::kExitIo;
    }
    return code;
  } catch (const std::exception& e) {
    std::cerr << "hybridcat: internal error: " << e.what() << '\n';
    return hybridcat::cli::kExitFailure;
  }
}
