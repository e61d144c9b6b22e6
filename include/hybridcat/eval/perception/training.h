#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/learning/mlp_classifier.h"
#include "hybridcat/render/dataset.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/vision/feature_extractor.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::eval::perception {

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
  /// The color network's inputs: the paper's a/b quarter averages, or those and lightness.
  vision::ColorInputs color_inputs = vision::ColorInputs::AB;
  learning::MlpOptions color{.hidden_nodes = 10};
  learning::MlpOptions shape{.hidden_nodes = 2};
  /// The color model's novelty model (docs/perception.md, P12), fitted on the a, b and L
  /// inputs of the same training objects, each counted once.
  learning::NoveltyOptions novelty;
  /// Threads for rendering and feature extraction (0: every core); the networks train on one
  /// thread, and the result does not depend on this.
  std::size_t threads = 0;
  /// Labeled photographs trained on next to the renders, e.g. of the user's own objects under
  /// the user's own camera and light (the paper trained on its robot's images). A photograph
  /// whose color is not one of the four classes (e.g. "other") trains only the shape network,
  /// and one of another shape only the color network.
  std::vector<io::LabelRow> photos;
  /// How many times each photograph's feature vectors count, >= 1: a few dozen photographs
  /// next to thousands of renders would otherwise barely move the networks.
  std::size_t photo_weight = 20;
  /// Where the photographs came from (e.g. the labels file), for the models' provenance.
  std::string photos_source;
  /// Adaptation only: a photograph whose color the models do not know, named by anything but
  /// "other" or "unknown" (a person's "this is orange"), adds that color as a class of its own
  /// (MlpClassifier::addExampleClass(), docs/perception.md P15). Off: such photographs are
  /// skipped, as before there were named classes.
  bool name_new_colors = true;

  std::optional<Error> validate() const;
};

struct PerceptionTrainingResult {
  learning::MlpClassifier color;
  learning::MlpClassifier shape;
  std::size_t samples = 0;  ///< feature vectors used (two per scene that segmented)
  std::size_t skipped = 0;  ///< segmentations that found no object
  double color_training_accuracy = 0;
  double shape_training_accuracy = 0;
  /// Photographs that trained the color and the shape network.
  std::size_t color_photos = 0;
  std::size_t shape_photos = 0;
  /// Photographs in which no object was found, so left out, with the reason.
  std::vector<Error> photos_left_out;
};

using TrainingProgress = std::function<void(std::size_t, std::size_t)>;

/// Models adapted to a site's photographs (docs/perception.md, P13).
struct PerceptionAdaptation {
  learning::MlpClassifier color;
  learning::MlpClassifier shape;
  std::size_t photos = 0;    ///< photographs of a color the models know or were given here
  std::size_t examples = 0;  ///< their vectors (one per segmentation mode that found the object)
  /// Photographs in which no object was found, so left out, with the reason.
  std::vector<Error> photos_left_out;
  /// The colors the photographs named that the models did not know, now classes, in order.
  std::vector<std::string> new_colors;
};

/// Adapts models to a site in seconds, without retraining a network: every photograph of one
/// of the four colors adds its color vectors (both segmentation modes of `options`) to the
/// color model's novelty model as site examples, so that an object nearer to one of them than
/// to any training render is answered with its label and is known. A photograph of a color
/// the models do not know adds it as a class (PerceptionTrainingOptions::name_new_colors);
/// one of "other", "unknown" or no color is skipped; an unreadable one is an error naming it. The
/// color model must have a novelty model (one `hybridcat train` of this version wrote); the shape
/// model is kept.
Result<PerceptionAdaptation> adaptPerceptionModels(learning::MlpClassifier color,
                                                   learning::MlpClassifier shape,
                                                   const std::vector<io::LabelRow>& photos,
                                                   const PerceptionTrainingOptions& options);

/// Renders the training scenes, extracts the paper's features from them and from the
/// photographs, and trains both MLPs (RPROP; 10 hidden nodes for color, 2 for shape). Same
/// options, same models, bit for bit. An unreadable photograph is an error naming it.
Result<PerceptionTrainingResult> trainPerceptionModels(const PerceptionTrainingOptions& options,
                                                       const TrainingProgress& progress = {});

}  // namespace hybridcat::eval::perception
