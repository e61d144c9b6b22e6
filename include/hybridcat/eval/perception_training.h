#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

#include "hybridcat/core/result.h"
#include "hybridcat/learning/mlp_classifier.h"
#include "hybridcat/render/dataset.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::eval {

/// How the paper's two classifiers are trained offline (paper: "Both classifiers are learned
/// offline, i.e. before the robot is presented objects").
struct PerceptionTrainingOptions {
  /// Seed of the training renders (render::datasetScene). The shipped models use the default.
  std::uint64_t seed = render::kTrainingSeed;
  /// Rendered scenes, >= 16 (a multiple of 16 keeps kinds and colors balanced).
  std::size_t scenes = 3200;
  render::SceneOptions scene;
  /// Features are taken through the same segmentation perception uses, so the networks learn
  /// the segmentation's own imperfections. Every scene is segmented in both modes, so one
  /// pair of models serves both.
  vision::SegmentationOptions segmentation;
  learning::MlpOptions color{.hidden_nodes = 10};
  learning::MlpOptions shape{.hidden_nodes = 2};
  /// Threads for rendering and feature extraction (0: every core); the networks train on one
  /// thread, and the result does not depend on this.
  std::size_t threads = 0;

  std::optional<Error> validate() const;
};

struct PerceptionTrainingResult {
  learning::MlpClassifier color;
  learning::MlpClassifier shape;
  std::size_t samples = 0;  ///< feature vectors used (two per scene that segmented)
  std::size_t skipped = 0;  ///< segmentations that found no object
  double color_training_accuracy = 0;
  double shape_training_accuracy = 0;
};

using TrainingProgress = std::function<void(std::size_t, std::size_t)>;

/// Renders the training scenes, extracts the paper's features and trains both MLPs (RPROP;
/// 10 hidden nodes for color, 2 for shape). Same options, same models, bit for bit.
Result<PerceptionTrainingResult> trainPerceptionModels(const PerceptionTrainingOptions& options,
                                                       const TrainingProgress& progress = {});

}  // namespace hybridcat::eval
