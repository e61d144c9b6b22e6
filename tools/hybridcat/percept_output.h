#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "hybridcat/core/schema.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::cli {

/// {"color": {"red": 0.91, ...}, "shape": {...}, "inputs": {"color": [8 values], "shape": [2]},
/// "box": [x, y, w, h] in original pixels, "competing": n}.
nlohmann::json perceptJson(const vision::Percept& percept, const Schema& schema);

/// A readable block: the image, per feature its percentages (best first) and inputs.
void printPercept(std::ostream& out,
                  const std::string& name,
                  const vision::Percept& percept,
                  const Schema& schema);

}  // namespace hybridcat::cli
