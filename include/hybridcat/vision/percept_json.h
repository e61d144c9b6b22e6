#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/core/schema.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::vision {

/// What perception saw, as `hybridcat classify --json` prints it: per feature the percentage of
/// each characteristic (4 decimals) and the network's inputs, the object's box in the image's
/// pixels, and how many other object-like regions competed: {"color": {"red": 0.91, ...},
/// "shape": {...}, "inputs": {"color": [8 values], "shape": [2]}, "box": [x, y, w, h],
/// "competing": n}.
nlohmann::json perceptToJson(const Percept& percept, const Schema& schema);

}  // namespace hybridcat::vision
