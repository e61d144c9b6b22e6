#include "model_adaptation.h"

#include <filesystem>

#include "cli_support.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::cli {

Result<eval::perception::PerceptionAdaptation> adaptModelsInto(
    const std::string& base,
    const eval::perception::PerceptionTrainingOptions& training,
    const std::string& output) {
  auto models = base.empty() ? vision::Perception::withShippedModels()
                             : vision::Perception::fromModelDirectory(base);
  if (!models) return models.error();
  const auto& channels = models->channels();
  auto adapted = eval::perception::adaptPerceptionModels(
      channels[0].classifier, channels[1].classifier, training.photos, training);
  if (!adapted) return adapted.error();
  if (auto error = createOutputDirectory(output)) return *error;
  const std::filesystem::path directory(output);
  if (auto saved = adapted->color.save((directory / vision::kColorModelFile).string()); !saved) {
    return saved.error();
  }
  if (auto saved = adapted->shape.save((directory / vision::kShapeModelFile).string()); !saved) {
    return saved.error();
  }
  return adapted;
}

Result<eval::perception::PerceptionAdaptation> adaptToCorrections(const std::string& corrections,
                                                                  const std::string& base,
                                                                  const std::string& output) {
  auto rows = io::readLabelsCsv(corrections);
  if (!rows) return rows.error();
  eval::perception::PerceptionTrainingOptions training;
  training.photos = std::move(*rows);
  training.photos_source = std::filesystem::path(corrections).filename().string();
  return adaptModelsInto(base, training, output);
}

Result<PerceptionFlags> startingPerception(const PerceptionFlags& given,
                                           const std::string& adapt_into) {
  PerceptionFlags flags = given;
  if (adapt_into.empty()) return flags;
  std::error_code ec;
  if (std::filesystem::equivalent(adapt_into, given.models, ec)) {
    return Error{ErrorCode::InvalidArgument,
                 "--adapt-into " + adapt_into +
                     ": the models it adapts from (--models) are there; name another directory"};
  }
  if (std::filesystem::exists(std::filesystem::path(adapt_into) / vision::kColorModelFile)) {
    flags.models = adapt_into;
  }
  return flags;
}

}  // namespace hybridcat::cli
