#include "gnuplot.h"

#include <cstdlib>
#include <filesystem>

namespace hybridcat::cli {
namespace {

std::string quoteForShell(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

Status runGnuplot(const std::string& directory, const std::string& script) {
  const std::string command = "cd " + quoteForShell(directory) + " && gnuplot " +
                              quoteForShell(script) + " 2> " + quoteForShell(script + ".log");
  if (std::system(command.c_str()) != 0) {
    return Error{ErrorCode::IoError,
                 "gnuplot failed to draw the figure (is gnuplot installed? see " +
                     (std::filesystem::path(directory) / (script + ".log")).string() + ")"};
  }
  return Ok{};
}

}  // namespace hybridcat::cli
