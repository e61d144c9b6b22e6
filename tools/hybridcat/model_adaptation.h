#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/training.h"

namespace hybridcat::cli {

/// The models of directory `base` (empty: the shipped ones) adapted to the photographs of
/// `training` (eval::perception::adaptPerceptionModels(), docs/perception.md P13 and P15) and
/// written into directory `output`, created if missing: what `train --adapt` and a session that
/// adapts as a person corrects colors (`session --adapt-into`) do.
Result<eval::perception::PerceptionAdaptation> adaptModelsInto(
    const std::string& base,
    const eval::perception::PerceptionTrainingOptions& training,
    const std::string& output);

}  // namespace hybridcat::cli
