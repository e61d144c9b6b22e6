#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/learning/mlp_classifier.h"
#include "hybridcat/vision/feature_extractor.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::vision {

/// The model files of a directory of trained models (`hybridcat train`, `--models`).
inline constexpr const char* kColorModelFile = "color_mlp.yml";
inline constexpr const char* kShapeModelFile = "shape_mlp.yml";
/// The characteristic an unknown value takes with PerceptionOptions::unknown_as_value.
inline constexpr const char* kUnknownValue = "unknown";

struct PerceptionOptions {
  SegmentationOptions segmentation;
  /// Run the feature channels concurrently for one frame (paper: the extractors "can be
  /// multithreaded"). Off by default: at these sizes a thread costs more than it saves.
  bool parallel = false;
  /// A channel whose classifier has a novelty model calls an object unknown when its novelty
  /// is above this (docs/perception.md, P12): 1 is the threshold the model was fitted with,
  /// higher answers more objects with a class, infinity never says unknown. > 0.
  double unknown_above = 1.0;
  /// Give the learner an unknown color as a value of its own (docs/perception.md, P12): every
  /// channel whose classifier has a novelty model gains the characteristic `unknown` in the
  /// schema, 1 for an unknown object (whose classes are then 0) and 0 for a known one (whose
  /// classes keep their percentages). Off: the schema is the classifiers' labels, as the
  /// paper's, and an unknown object is given to the learner as its nearest classes.
  bool unknown_as_value = false;

  std::optional<Error> validate() const;
};

/// What perception saw in one image.
struct Percept {
  Segmentation segmentation;
  /// Per feature channel, in channel order: the classifier inputs and the class percentages
  /// (labels of that channel's classifier, each in [0, 1], summing to 1).
  std::vector<std::vector<float>> inputs;
  std::vector<std::vector<double>> percentages;
  /// Per channel, how unlike the classifier's training data the object is (NoveltyModel:
  /// above 1 farther than nearly all of its class's examples); empty where the classifier has
  /// no novelty model.
  std::vector<std::optional<double>> novelty;
  /// Per channel, whether the object is unknown to it: its novelty is above
  /// PerceptionOptions::unknown_above. The percentages still name the nearest classes.
  std::vector<bool> unknown;
  /// Per channel, whether the answer is that of a site example (docs/perception.md, P13): the
  /// object lies nearer to one of the user's own labeled pictures than to any training render,
  /// and its percentages are that picture's class alone.
  std::vector<bool> by_example;
  /// Per channel, whether the schema gives it the characteristic `unknown`
  /// (PerceptionOptions::unknown_as_value and a novelty model).
  std::vector<bool> unknown_value;

  /// The learner's values of channel f, in schema() order: its percentages, and with
  /// unknown_value[f] the value of `unknown` after them (an unknown object: the classes 0).
  std::vector<double> featureValues(std::size_t f) const;
  /// Every channel's featureValues() concatenated: one object for the learner.
  std::vector<double> featureValues() const;
};

/// One feature: its extractor and the classifier that turns the extractor's inputs into class
/// percentages. The extractor's name, the classifier's feature and its input count must agree.
struct FeatureChannel {
  std::shared_ptr<const FeatureExtractor> extractor;
  learning::MlpClassifier classifier;
  /// What gives the classifier's novelty model its inputs, when it has one (for color: the
  /// quarters with lightness); without it the model reads the classifier's inputs.
  std::shared_ptr<const FeatureExtractor> novelty_extractor;
};

/// The subsymbolic half (paper: "Feature extraction"): segmentation, then per feature an
/// extractor and an MLP, giving one percentage vector per feature. Immutable after creation
/// and safe to use from several threads.
class Perception {
 public:
  static Result<Perception> create(std::vector<FeatureChannel> channels,
                                   const PerceptionOptions& options = {});
  /// The paper's two channels, color (ColorQuarterExtractor) and shape (ShapeRatioExtractor),
  /// with the given classifiers. A color model with 12 inputs gets ColorInputs::ABL.
  static Result<Perception> paper(learning::MlpClassifier color,
                                  learning::MlpClassifier shape,
                                  const PerceptionOptions& options = {});
  /// The paper's channels with the models shipped in the library (models/ in the source).
  static Result<Perception> withShippedModels(const PerceptionOptions& options = {});
  /// The paper's channels with the models `hybridcat train` wrote into `directory`
  /// (kColorModelFile and kShapeModelFile).
  static Result<Perception> fromModelDirectory(const std::string& directory,
                                               const PerceptionOptions& options = {});

  /// Perceives the one object of an 8-bit BGR `image`; `name` labels error messages.
  Result<Percept> perceive(const cv::Mat& image, std::string_view name = "image") const;
  /// Perceives every object of `image` (segmentObjects()), left to right. Errors name the
  /// object ("NAME object 2") whose features failed; NoObject when there is none.
  Result<std::vector<Percept>> perceiveAll(const cv::Mat& image,
                                           std::string_view name = "image") const;

  /// The learner schema this perception produces: one feature per channel, its classifier's
  /// labels as characteristics (and `unknown` after them, with unknown_as_value). For the
  /// paper's channels: Schema::sortingScenario().
  const Schema& schema() const { return schema_; }
  const std::vector<FeatureChannel>& channels() const { return channels_; }
  const PerceptionOptions& options() const { return options_; }

 private:
  Perception(std::vector<FeatureChannel> channels, Schema schema, PerceptionOptions options)
      : channels_(std::move(channels)), schema_(std::move(schema)), options_(options) {}

  // Features, percentages and novelty of one segmented object.
  Result<Percept> describe(Segmentation segmentation, std::string_view name) const;

  std::vector<FeatureChannel> channels_;
  Schema schema_;
  PerceptionOptions options_;
};

/// The YAML of the shipped models, compiled into the library.
std::string_view shippedColorModel();
std::string_view shippedShapeModel();

}  // namespace hybridcat::vision
