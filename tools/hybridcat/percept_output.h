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

}  // namespace hybridcat::cli
