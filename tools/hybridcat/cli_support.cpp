#include "cli_support.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>

namespace hybridcat::cli {

int reportError(const Error& error) {
  std::cerr << "hybridcat: " << error.message << '\n';
  switch (error.code) {
    case ErrorCode::InvalidArgument:
      return kExitUsage;
    case ErrorCode::InvalidInput:
    case ErrorCode::ParseError:
      return kExitBadInput;
    case ErrorCode::IoError:
      return kExitIo;
    case ErrorCode::Unsupported:
      return kExitUnsupported;
    case ErrorCode::NoObject:
      return kExitBadInput;
  }
  return kExitFailure;
}

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::operator()(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  if (terminal_) {
    std::fprintf(stderr, "\r%s: %zu/%zu", label_.c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
  } else {
    const std::size_t decile = done * 10 / total;
    if (decile > last_decile_ || done == total) {
      last_decile_ = decile;
      std::fprintf(stderr, "%s: %zu/%zu\n", label_.c_str(), done, total);
    }
  }
  std::fflush(stderr);
}

}  // namespace hybridcat::cli
