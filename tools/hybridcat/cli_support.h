#pragma once

#include <cstddef>
#include <string>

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

/// Progress on stderr: "label: done/total", redrawn in place on a terminal, a line every 10%
/// otherwise. Thread-safe.
class Progress {
 public:
  explicit Progress(std::string label, bool enabled = true);
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool enabled_;
  bool terminal_;
  std::size_t last_decile_ = 0;
};

}  // namespace hybridcat::cli
