#pragma once

#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/training.h"
#include "perception_flags.h"

namespace hybridcat::cli {

/// The models of directory `base` (empty: the shipped ones) adapted to the photographs of
/// `training` (eval::perception::adaptPerceptionModels(), docs/perception.md P13 and P15) and
/// written into directory `output`, created if missing: what `train --adapt` and a session that
/// adapts as a person corrects colors (`session --adapt-into`) do.
Result<eval::perception::PerceptionAdaptation> adaptModelsInto(
    const std::string& base,
    const eval::perception::PerceptionTrainingOptions& training,
    const std::string& output);

/// The models of `base` (empty: the shipped ones) adapted to every picture of the labels file
/// `corrections` (the colors a person corrected, session::ColorCorrections) into `output`.
Result<eval::perception::PerceptionAdaptation> adaptToCorrections(const std::string& corrections,
                                                                  const std::string& base,
                                                                  const std::string& output);

/// The perception a command with `--adapt-into DIR` starts with: the given flags, with DIR's
/// models where an earlier run adapted them there (it adapts again from the given models,
/// never from DIR's own, so that no picture counts twice); an error where DIR is the
/// `--models` directory.
Result<PerceptionFlags> startingPerception(const PerceptionFlags& given,
                                           const std::string& adapt_into);

}  // namespace hybridcat::cli
