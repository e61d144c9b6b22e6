#pragma once

#include <string>
#include <string_view>

#include "hybridcat/core/result.h"

namespace hybridcat::io {

/// Draws a Graphviz DOT text with Graphviz's `dot` program and returns the drawing in `format`
/// ("svg" or "png"). The DOT goes through a private temporary file and the drawing comes back
/// on a pipe, so nothing named by a caller is touched. An IoError when `dot` is missing or
/// fails; InvalidArgument for another format.
Result<std::string> drawDot(const std::string& dot, std::string_view format);

}  // namespace hybridcat::io
