#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat::cli {

/// `text` quoted for a POSIX shell, whatever it contains.
std::string shellQuote(const std::string& text);

/// Runs `program` with `arguments` (each quoted) in `directory` (empty: here), its standard
/// output and error going to `log` (empty: discarded). `what` names the task in the error.
Status runTool(const std::string& directory,
               const std::string& program,
               const std::vector<std::string>& arguments,
               const std::string& log,
               const std::string& what);

}  // namespace hybridcat::cli
