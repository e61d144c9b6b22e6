#pragma once

#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/wcst/card_test.h"

namespace hybridcat::cli {

/// Writes, for one learner test, DIR/wcst_weights.{png,svg} (the weights of color, form,
/// number and experience after every card, the rule changes marked) and
/// DIR/wcst_errors.{png,svg} (errors per category), with their data and gnuplot script.
Status writeWcstPlots(const std::string& directory, const eval::wcst::TestRecord& test);

}  // namespace hybridcat::cli
