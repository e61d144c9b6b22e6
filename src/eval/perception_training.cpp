#include "hybridcat/eval/perception_training.h"

#include <atomic>
#include <cstdio>
#include <string>

#include "hybridcat/vision/feature_extractor.h"
#include "parallel_for.h"

namespace hybridcat::eval {
namespace {

// A number as people write it (0.3, 4.5), not std::to_string's 0.300000.
std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

constexpr int kColorInputs = 8;
constexpr int kShapeInputs = 2;

struct SceneFeatures {
  std::vector<std::vector<float>> color;  // one per segmentation mode that found the object
  std::vector<std::vector<float>> shape;
  int color_label = 0;
  int shape_label = 0;
  std::size_t skipped = 0;
};

double trainingAccuracy(const learning::MlpClassifier& model,
                        const cv::Mat& inputs,
                        const std::vector<int>& labels) {
  std::size_t correct = 0;
  for (int r = 0; r < inputs.rows; ++r) {
    auto answer = model.classify(
        std::span<const float>(inputs.ptr<float>(r), static_cast<std::size_t>(inputs.cols)));
    if (!answer) continue;
    const auto best = std::max_element(answer->begin(), answer->end()) - answer->begin();
    correct += best == labels[static_cast<std::size_t>(r)];
  }
  return static_cast<double>(correct) / inputs.rows;
}

}  // namespace

std::optional<Error> PerceptionTrainingOptions::validate() const {
  if (scenes < 16) return Error{ErrorCode::InvalidArgument, "training needs at least 16 scenes"};
  if (auto error = scene.validate()) return error;
  if (auto error = segmentation.validate()) return error;
  if (auto error = color.validate()) return error;
  return shape.validate();
}

Result<PerceptionTrainingResult> trainPerceptionModels(const PerceptionTrainingOptions& options,
                                                       const TrainingProgress& progress) {
  if (auto error = options.validate()) return *error;
  std::vector<SceneFeatures> features(options.scenes);
  std::atomic<std::size_t> done{0};
  const vision::ColorQuarterExtractor color_extractor;
  const vision::ShapeRatioExtractor shape_extractor;
  detail::parallelFor(options.scenes, options.threads, [&](std::size_t i) {
    const render::SceneSpec spec = render::datasetScene(options.seed, i, options.scene);
    const render::RenderedScene scene = render::renderScene(spec);
    SceneFeatures& out = features[i];
    out.color_label = static_cast<int>(spec.color);
    out.shape_label = render::shapeClassOf(spec.kind) == "circular" ? 0 : 1;
    for (vision::SegmentationMode mode :
         {vision::SegmentationMode::Accurate, vision::SegmentationMode::Fast}) {
      vision::SegmentationOptions segmentation = options.segmentation;
      segmentation.mode = mode;
      auto found = vision::segmentObject(scene.image, segmentation);
      if (!found) {
        ++out.skipped;
        continue;
      }
      auto color = color_extractor.extract(*found);
      auto shape = shape_extractor.extract(*found);
      if (!color || !shape) {
        ++out.skipped;
        continue;
      }
      out.color.push_back(std::move(*color));
      out.shape.push_back(std::move(*shape));
    }
    if (progress) progress(++done, options.scenes);
  });

  PerceptionTrainingResult result;
  std::size_t rows = 0;
  for (const SceneFeatures& f : features) {
    rows += f.color.size();
    result.skipped += f.skipped;
  }
  if (rows < 16) return Error{ErrorCode::InvalidInput, "too few training scenes segmented"};
  cv::Mat color_inputs(static_cast<int>(rows), kColorInputs, CV_32F);
  cv::Mat shape_inputs(static_cast<int>(rows), kShapeInputs, CV_32F);
  std::vector<int> color_labels;
  std::vector<int> shape_labels;
  int row = 0;
  for (const SceneFeatures& f : features) {
    for (std::size_t k = 0; k < f.color.size(); ++k, ++row) {
      std::copy(f.color[k].begin(), f.color[k].end(), color_inputs.ptr<float>(row));
      std::copy(f.shape[k].begin(), f.shape[k].end(), shape_inputs.ptr<float>(row));
      color_labels.push_back(f.color_label);
      shape_labels.push_back(f.shape_label);
    }
  }
  result.samples = rows;
  auto color = learning::MlpClassifier::train("color", {"red", "green", "yellow", "brown"},
                                              color_inputs, color_labels, options.color);
  if (!color) return color.error();
  auto shape = learning::MlpClassifier::train("shape", {"circular", "rectangular"}, shape_inputs,
                                              shape_labels, options.shape);
  if (!shape) return shape.error();
  result.color_training_accuracy = trainingAccuracy(*color, color_inputs, color_labels);
  result.shape_training_accuracy = trainingAccuracy(*shape, shape_inputs, shape_labels);
  const std::string provenance =
      "hybridcat train: palette " + std::string(render::toString(options.scene.palette)) +
      ", seed " + std::to_string(options.seed) + ", " + std::to_string(options.scenes) +
      " scenes of " + std::to_string(options.scene.width) + "x" +
      std::to_string(options.scene.height) + ", hard-case rate " +
      formatShort(options.scene.hard_case_rate) + ", segmentation threshold " +
      formatShort(options.segmentation.threshold) + ", darkening weight " +
      formatShort(options.segmentation.darkening_weight);
  color->setProvenance(provenance);
  shape->setProvenance(provenance);
  result.color = std::move(*color);
  result.shape = std::move(*shape);
  return result;
}

}  // namespace hybridcat::eval
