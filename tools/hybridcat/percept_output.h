#pragma once

#include <iosfwd>
#include <string>

#include "hybridcat/core/schema.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::cli {

/// A readable block: the image, per feature its percentages (best first) and inputs.
void printPercept(std::ostream& out,
                  const std::string& name,
                  const vision::Percept& percept,
                  const Schema& schema);

/// The answer in a few words: per channel its best class, or "unknown" ("red circular").
std::string perceptCaption(const vision::Perception& perception, const vision::Percept& percept);

}  // namespace hybridcat::cli
