#include "cli_support.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>

namespace hybridcat::cli {

std::optional<Error> missingPath(const std::string& path, std::string_view option, PathKind kind) {
  if (path.empty()) return std::nullopt;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  const bool directory = kind == PathKind::Directory;
  if (!std::filesystem::exists(status)) {
    return Error{ErrorCode::IoError, std::string(option) + ": " + path + ": no such " +
                                         (directory ? "folder" : "file")};
  }
  if (directory != std::filesystem::is_directory(status)) {
    return Error{ErrorCode::IoError,
                 std::string(option) + ": " + path + " is " +
                     (directory ? "a file, not a folder" : "a folder, not a file")};
  }
  return std::nullopt;
}

std::optional<Error> createOutputDirectory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return Error{ErrorCode::IoError, path + ": cannot create (" + ec.message() + ")"};
  return std::nullopt;
}

const CLI::Validator& within64Bits() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [rest, status] = std::from_chars(text.data(), end, value);
        if (status == std::errc::result_out_of_range) {
          return "'" + text + "' is beyond the largest 64-bit value, 18446744073709551615";
        }
        if (status != std::errc() || rest != end) return "'" + text + "' is not a whole number";
        return {};
      },
      "UINT64");
  return validator;
}

std::optional<Error> countBeyond(std::size_t count,
                                 std::size_t limit,
                                 std::string_view option,
                                 std::string_view what,
                                 std::string_view why) {
  if (count <= limit) return std::nullopt;
  return Error{ErrorCode::InvalidArgument, std::string(option) + " " + std::to_string(count) +
                                               ": at most " + std::to_string(limit) + " " +
                                               std::string(what) + " in one run, " +
                                               std::string(why)};
}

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
    // A line every 10%, and at least every five seconds of a long run, so a log shows it alive.
    const std::size_t decile = done * 10 / total;
    const auto now = std::chrono::steady_clock::now();
    if (decile > last_decile_ || done == total || now - last_line_ >= std::chrono::seconds(5)) {
      last_decile_ = decile;
      last_line_ = now;
      std::fprintf(stderr, "%s: %zu/%zu\n", label_.c_str(), done, total);
    }
  }
  std::fflush(stderr);
}

}  // namespace hybridcat::cli
