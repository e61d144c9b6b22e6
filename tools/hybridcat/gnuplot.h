#pragma once

#include <string>

#include "hybridcat/core/result.h"

namespace hybridcat::cli {

/// Runs `gnuplot SCRIPT` in `directory`, its messages going to SCRIPT.log there.
Status runGnuplot(const std::string& directory, const std::string& script);

}  // namespace hybridcat::cli
