#include "hybridcat/eval/perception/evaluation_json.h"

#include <cmath>
#include <map>
#include <string>

namespace hybridcat::eval::perception {

nlohmann::json confusionToJson(const ConfusionMatrix& m) {
  auto number = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  nlohmann::json out;
  out["accuracy"] = number(m.accuracy());
  nlohmann::json confusion = nlohmann::json::object();
  for (std::size_t c = 0; c < m.classes().size(); ++c) {
    const std::string& name = m.classes()[c];
    out[name] = {{"recall", number(m.recall(c))},
                 {"precision", number(m.precision(c))},
                 {"support", m.support(c)}};
    confusion[name] = m.counts()[c];
  }
  out["confusion"] = confusion;
  out["confusion_columns"] = m.classes();
  out["confusion_columns"].push_back("none");
  nlohmann::json unknown = nlohmann::json::object();
  for (const auto& [name, row] : m.unknown()) unknown[name] = row;
  out["unknown"] = unknown;
  return out;
}

nlohmann::json answersToJson(const PerceptionEvaluation& evaluation) {
  auto name_or_null = [](const std::string& name) {
    return name.empty() ? nlohmann::json() : nlohmann::json(name);
  };
  nlohmann::json out = nlohmann::json::array();
  for (const ImageAnswer& answer : evaluation.answers) {
    nlohmann::json entry = {{"file", answer.name},
                            {"color", answer.color},
                            {"color_answer", name_or_null(answer.color_answer)},
                            {"shape", answer.shape},
                            {"shape_answer", name_or_null(answer.shape_answer)}};
    if (answer.mask_iou) entry["mask_iou"] = *answer.mask_iou;
    out.push_back(std::move(entry));
  }
  return out;
}

std::optional<PaperTableEntry> paperTableEntry(std::string_view class_name) {
  static const std::map<std::string, PaperTableEntry, std::less<>> kPaperTable{
      {"red", {0.82, 1.0}},   {"green", {0.86, 0.93}},   {"yellow", {0.96, 1.0}},
      {"brown", {1.0, 0.77}}, {"circular", {1.0, 0.97}}, {"rectangular", {0.97, 1.0}}};
  const auto entry = kPaperTable.find(class_name);
  if (entry == kPaperTable.end()) return std::nullopt;
  return entry->second;
}

}  // namespace hybridcat::eval::perception
