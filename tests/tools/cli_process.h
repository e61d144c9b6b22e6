#pragma once

// Running the built hybridcat binary (HYBRIDCAT_CLI) and shell commands from the CLI tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace hybridcat::test_support {

struct CliOutput {
  int exit_code = -1;
  std::string out;  ///< standard output; standard error is dropped
};

/// Runs a shell command line and collects what it writes to its standard output.
inline CliOutput captureCommand(const std::string& command) {
  CliOutput result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// Runs `hybridcat <arguments>` and collects its standard output and exit code.
inline CliOutput runCli(const std::string& arguments) {
  return captureCommand(std::string(HYBRIDCAT_CLI) + " " + arguments + " 2>/dev/null");
}

/// Runs `hybridcat <arguments>` and collects its standard error (in `out`) and exit code.
inline CliOutput runCliForErrors(const std::string& arguments) {
  return captureCommand(std::string(HYBRIDCAT_CLI) + " " + arguments + " 2>&1 >/dev/null");
}

/// Runs a shell command line and returns its exit code (-1 if it did not exit normally).
inline int runShell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// An empty directory <tmp>/<prefix><name>, emptied first if it exists.
inline std::filesystem::path scratchDirectory(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace hybridcat::test_support
