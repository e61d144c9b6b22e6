#include "shell.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace hybridcat::cli {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

Status runTool(const std::string& directory,
               const std::string& program,
               const std::vector<std::string>& arguments,
               const std::string& log,
               const std::string& what) {
  // The log is named from the caller's working directory, but the program runs in `directory`.
  std::string log_path = log;
  if (!log.empty()) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(log, ec);
    if (!ec) log_path = absolute.string();
  }
  std::string command;
  if (!directory.empty()) {
    command += "cd ";
    command += shellQuote(directory);
    command += " && ";
  }
  command += program;
  for (const std::string& argument : arguments) {
    command += ' ';
    command += shellQuote(argument);
  }
  command += " > ";
  command += log_path.empty() ? std::string("/dev/null") : shellQuote(log_path);
  command += " 2>&1";
  if (std::system(command.c_str()) != 0) {
    return Error{ErrorCode::IoError, what + " failed (is " + program + " installed?" +
                                         (log.empty() ? std::string(")") : "; see " + log + ")")};
  }
  return Ok{};
}

}  // namespace hybridcat::cli
