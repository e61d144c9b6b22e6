#pragma once

#include <cstddef>
#include <functional>

namespace hybridcat::eval {

/// Called as (finished, total) while a long experiment runs, possibly from worker threads as
/// runs finish: it must be thread-safe.
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

}  // namespace hybridcat::eval
