#include "hybridcat/eval/perception/evaluation_json.h"

#include <cmath>
#include <map>
#include <string>

#include "hybridcat/eval/perception/open_set.h"
#include "hybridcat/vision/perception.h"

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
    if (answer.color_novelty) entry["color_novelty"] = *answer.color_novelty;
    if (!answer.color_detail.empty()) entry["color_detail"] = answer.color_detail;
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json openSetToJson(const PerceptionEvaluation& evaluation, double limit) {
  const std::vector<double> limits = defaultOpenSetLimits();
  nlohmann::json curve = nlohmann::json::array();
  for (const OpenSetPoint& point :
       openSetCurve(evaluation.answers, evaluation.color.classes(), limits)) {
    curve.push_back({{"limit", point.limit},
                     {"known", point.known},
                     {"known_correct", point.known_correct},
                     {"known_unknown", point.known_unknown},
                     {"others", point.others},
                     {"others_unknown", point.others_unknown}});
  }
  nlohmann::json colors = nlohmann::json::array();
  for (const UnknownByColor& group :
       unknownByColor(evaluation.answers, evaluation.color.classes(), limit)) {
    colors.push_back({{"color", group.color},
                      {"known", group.known},
                      {"objects", group.objects},
                      {"unknown", group.called_unknown}});
  }
  return {{"limit", limit}, {"curve", curve}, {"colors", colors}};
}

namespace {

nlohmann::json failureMessages(const std::vector<Error>& failures) {
  nlohmann::json out = nlohmann::json::array();
  for (const Error& e : failures) out.push_back(e.message);
  return out;
}

}  // namespace

nlohmann::json evaluationDocument(const PerceptionEvaluation& evaluation,
                                  const vision::Perception& perception,
                                  const EvaluatedImages& images,
                                  const PerceptionEvaluation* neighbours) {
  nlohmann::json out;
  out["images"] = evaluation.images;
  out["mode"] = images.mode;
  out["source"] = images.source;
  if (images.seed) out["seed"] = *images.seed;
  if (!images.palette.empty()) out["palette"] = images.palette;
  out["color"] = confusionToJson(evaluation.color);
  out["shape"] = confusionToJson(evaluation.shape);
  nlohmann::json models;
  for (const vision::FeatureChannel& channel : perception.channels()) {
    models[channel.classifier.feature()] = channel.classifier.provenance();
  }
  out["models"] = models;
  out["failed"] = evaluation.failures.size();
  out["competing"] = evaluation.competing;
  out["failures"] = failureMessages(evaluation.failures);
  if (const auto overlap = summariseMaskOverlap(evaluation.mask_iou)) {
    out["mask_iou"] = {{"median", overlap->median},
                       {"p10", overlap->p10},
                       {"at_least_0.9", overlap->share_at_least_0_9}};
  }
  out["answers"] = answersToJson(evaluation);
  if (const auto& color = perception.channels().front().classifier; color.novelty() != nullptr) {
    out["open_set"] = openSetToJson(evaluation, perception.options().unknown_above);
  }
  if (neighbours != nullptr) {
    out["neighbours"] = {{"k", images.neighbours},
                         {"color", confusionToJson(neighbours->color)},
                         {"shape", confusionToJson(neighbours->shape)},
                         {"answers", answersToJson(*neighbours)}};
  }
  return out;
}

nlohmann::json crossValidationDocument(const CrossValidation& result,
                                       const CrossValidationOptions& options,
                                       const EvaluatedImages& images,
                                       std::size_t image_count) {
  nlohmann::json out;
  out["images"] = image_count;
  out["mode"] = images.mode;
  out["source"] = images.source;
  out["palette"] = images.palette;
  out["cross_validation"] = {{"folds", result.folds},
                             {"groups", result.groups},
                             {"photo_weight", options.training.photo_weight},
                             {"training_scenes", options.training.scenes},
                             {"color_inputs", vision::toString(options.training.color_inputs)}};
  out["color"] = confusionToJson(result.with_photos.color);
  out["shape"] = confusionToJson(result.with_photos.shape);
  out["renders_only"] = {
      {"color", confusionToJson(result.renders_only.color)},
      {"shape", confusionToJson(result.renders_only.shape)},
      {"answers", answersToJson(result.renders_only)},
      {"open_set", openSetToJson(result.renders_only, options.perception.unknown_above)}};
  out["open_set"] = openSetToJson(result.with_photos, options.perception.unknown_above);
  out["failed"] = result.with_photos.failures.size();
  out["failures"] = failureMessages(result.with_photos.failures);
  out["answers"] = answersToJson(result.with_photos);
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
