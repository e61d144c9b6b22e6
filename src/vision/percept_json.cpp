#include "hybridcat/vision/percept_json.h"

#include <cmath>

namespace hybridcat::vision {

nlohmann::json perceptToJson(const Percept& percept, const Schema& schema) {
  nlohmann::json entry;
  nlohmann::json inputs;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    const Feature& feature = schema.feature(f);
    nlohmann::json classes = nlohmann::json::object();
    // The network's percentages, then (unknown_as_value) the learner's value of `unknown`.
    const std::vector<double> values = percept.featureValues(f);
    for (std::size_t c = 0; c < feature.characteristics.size(); ++c) {
      const double value =
          c < percept.percentages[f].size() ? percept.percentages[f][c] : values.at(c);
      // Rounded to 4 decimals: percentages, not the network's full float precision.
      classes[feature.characteristics[c]] = std::round(value * 1e4) / 1e4;
    }
    entry[feature.name] = classes;
    inputs[feature.name] = percept.inputs[f];
  }
  entry["inputs"] = inputs;
  // Only where a model can tell: a model without a novelty model never says unknown.
  nlohmann::json novelty = nlohmann::json::object();
  nlohmann::json unknown = nlohmann::json::array();
  for (std::size_t f = 0; f < schema.featureCount() && f < percept.novelty.size(); ++f) {
    if (!percept.novelty[f]) continue;
    novelty[schema.feature(f).name] = std::round(*percept.novelty[f] * 1e4) / 1e4;
    if (percept.unknown[f]) unknown.push_back(schema.feature(f).name);
  }
  if (!novelty.empty()) {
    entry["novelty"] = novelty;
    entry["unknown"] = unknown;
  }
  nlohmann::json by_example = nlohmann::json::array();
  for (std::size_t f = 0; f < schema.featureCount() && f < percept.by_example.size(); ++f) {
    if (percept.by_example[f]) by_example.push_back(schema.feature(f).name);
  }
  if (!by_example.empty()) entry["by_example"] = by_example;
  const Segmentation& s = percept.segmentation;
  const double k = 1.0 / s.scale;
  entry["box"] = {std::lround(s.box.x * k), std::lround(s.box.y * k), std::lround(s.box.width * k),
                  std::lround(s.box.height * k)};
  entry["competing"] = s.competing;
  entry["solidity"] = std::round(s.solidity * 1e3) / 1e3;
  return entry;
}

}  // namespace hybridcat::vision
