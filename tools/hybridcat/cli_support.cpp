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

std::string formatNumber(double value, int digits) {
  if (std::isinf(value)) return "never";
  if (std::isnan(value)) return "-";
  char buffer[64];
  // Whole numbers print without decimals, also when they are whole only after rounding to
  // `digits` (100 * 0.58 is 57.99999999999999: "58", not "58.0").
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(value * scale) / scale;
  if (rounded == std::round(rounded) && std::abs(value) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", rounded + 0.0);  // + 0.0: no "-0"
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  }
  return buffer;
}

}  // namespace hybridcat::cli
