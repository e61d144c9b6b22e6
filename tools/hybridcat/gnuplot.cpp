#include "gnuplot.h"

#include <filesystem>

#include "shell.h"

namespace hybridcat::cli {

Status runGnuplot(const std::string& directory, const std::string& script) {
  const std::string log = (std::filesystem::path(directory) / (script + ".log")).string();
  return runTool(directory, "gnuplot", {script}, log, "gnuplot drawing the figure");
}

}  // namespace hybridcat::cli
