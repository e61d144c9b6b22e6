#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "hybridcat/core/error.h"
#include "hybridcat/core/format.h"

namespace hybridcat::cli {

/// Exit codes of the tool (also in README.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,      ///< anything else that went wrong
  kExitUsage = 2,        ///< bad options or parameters
  kExitBadInput = 3,     ///< malformed input data (objects, streams, rewards)
  kExitIo = 4,           ///< files that cannot be read or written
  kExitUnsupported = 5,  ///< a feature or format this build does not support
};

/// Prints "hybridcat: <message>" to stderr and returns the exit code for the error.
int reportError(const Error& error);

/// What an option names on disk. A path that is not there is an input that cannot be read
/// (exit 4, the README's), not a bad option: CLI11's ExistingFile check would exit 2.
enum class PathKind { File, Directory };
/// nullopt when `path` is empty (the option was not given) or names an existing `kind`;
/// otherwise an IoError naming the option and the path.
std::optional<Error> missingPath(const std::string& path, std::string_view option, PathKind kind);

/// Creates the folder a command writes into (and its parents); an IoError naming it when that
/// fails. Commands call it before their work, so that a folder that cannot be made is said at
/// once and not after a long run.
std::optional<Error> createOutputDirectory(const std::string& path);

/// nullopt when `count` is at most `limit`; otherwise an error saying that `option` allows
/// `limit` `what` in one run, and why (`why`: what each one keeps in memory, and what to do).
std::optional<Error> countBeyond(std::size_t count,
                                 std::size_t limit,
                                 std::string_view option,
                                 std::string_view what,
                                 std::string_view why);

/// Checks that an integer option's text is a whole number within 64 bits: CLI11 itself would
/// clamp 2^64 to 2^64 - 1 without a word, and a seed changed silently is another run.
const CLI::Validator& within64Bits();

/// Progress on stderr: "label: done/total", redrawn in place on a terminal, otherwise a line
/// every 10% and at least every five seconds. Thread-safe.
class Progress {
 public:
  explicit Progress(std::string label, bool enabled = true);
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool enabled_;
  bool terminal_;
  std::size_t last_decile_ = 0;
  std::chrono::steady_clock::time_point last_line_ = std::chrono::steady_clock::now();
};

}  // namespace hybridcat::cli
