#include "model_adaptation.h"

#include <filesystem>

#include "cli_support.h"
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

}  // namespace hybridcat::cli
