#include "hybridcat/vision/percept_json.h"

#include <cmath>

namespace hybridcat::vision {

nlohmann::json perceptToJson(const Percept& percept, const Schema& schema) {
  nlohmann::json entry;
  nlohmann::json inputs;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    const Feature& feature = schema.feature(f);
    nlohmann::json classes = nlohmann::json::object();
    for (std::size_t c = 0; c < feature.characteristics.size(); ++c) {
      // Rounded to 4 decimals: percentages, not the network's full float precision.
      classes[feature.characteristics[c]] = std::round(percept.percentages[f][c] * 1e4) / 1e4;
    }
    entry[feature.name] = classes;
    inputs[feature.name] = percept.inputs[f];
  }
  entry["inputs"] = inputs;
  const Segmentation& s = percept.segmentation;
  const double k = 1.0 / s.scale;
  entry["box"] = {std::lround(s.box.x * k), std::lround(s.box.y * k), std::lround(s.box.width * k),
                  std::lround(s.box.height * k)};
  entry["competing"] = s.competing;
  return entry;
}

}  // namespace hybridcat::vision
