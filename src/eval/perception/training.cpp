#include "hybridcat/eval/perception/training.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>

#include "../parallel_for.h"
#include "hybridcat/render/color_classes.h"
#include "hybridcat/vision/feature_extractor.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/perception.h"
#include "training_examples.h"

namespace hybridcat::eval::perception {
namespace {

// A number as people write it (0.3, 4.5), not std::to_string's 0.300000.
std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

constexpr int kShapeInputs = 2;
constexpr int kColorClasses = 4;
constexpr int kCircular = 0;
constexpr int kRectangular = 1;

// Adds the vectors of `image` found by each segmentation mode to `example`.
void extractInBothModes(const cv::Mat& image,
                        const PerceptionTrainingOptions& options,
                        detail::TrainingExample& example) {
  const vision::ColorQuarterExtractor color_extractor(options.color_inputs);
  const vision::ColorQuarterExtractor novelty_extractor(vision::ColorInputs::ABL);
  const vision::ShapeRatioExtractor shape_extractor;
  // Every image is segmented in both modes, so one pair of models serves both.
  for (vision::SegmentationMode mode :
       {vision::SegmentationMode::Accurate, vision::SegmentationMode::Fast}) {
    vision::SegmentationOptions segmentation = options.segmentation;
    segmentation.mode = mode;
    auto found = vision::segmentObject(image, segmentation);
    if (!found) {
      ++example.skipped;
      continue;
    }
    auto color = color_extractor.extract(*found);
    auto shape = shape_extractor.extract(*found);
    auto novelty = novelty_extractor.extract(*found);
    if (!color || !shape || !novelty) {
      ++example.skipped;
      continue;
    }
    example.color.push_back(std::move(*color));
    example.shape.push_back(std::move(*shape));
    example.color_novelty.push_back(std::move(*novelty));
  }
}

int colorLabelOf(const std::string& name) {
  const auto color = enumNames(render::ColorClass{}).find(name);
  if (!color || *color == render::ColorClass::Other) return -1;
  return static_cast<int>(*color);
}

int shapeLabelOf(const std::string& name) {
  if (name == "circular") return kCircular;
  if (name == "rectangular") return kRectangular;
  return -1;
}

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

// One network's training rows: every vector of every example whose label is a class of the
// network, `weight` times.
struct TrainingRows {
  cv::Mat inputs;
  std::vector<int> labels;
  std::vector<int> groups;  // the example each row came from, in order
};

template <typename Vectors, typename Label>
TrainingRows collectRows(const std::vector<detail::WeightedExample>& examples,
                         int columns,
                         Vectors vectors_of,
                         Label label_of) {
  std::size_t rows = 0;
  for (const auto& [example, weight] : examples) {
    if (label_of(*example) >= 0) rows += vectors_of(*example).size() * weight;
  }
  TrainingRows out;
  out.inputs.create(static_cast<int>(rows), columns, CV_32F);
  out.labels.reserve(rows);
  int row = 0;
  for (std::size_t e = 0; e < examples.size(); ++e) {
    const auto& [example, weight] = examples[e];
    const int label = label_of(*example);
    if (label < 0) continue;
    for (std::size_t copy = 0; copy < weight; ++copy) {
      for (const std::vector<float>& vector : vectors_of(*example)) {
        std::copy(vector.begin(), vector.end(), out.inputs.ptr<float>(row++));
        out.labels.push_back(label);
        out.groups.push_back(static_cast<int>(e));
      }
    }
  }
  return out;
}

std::string provenanceOf(const PerceptionTrainingOptions& options) {
  std::string text = "hybridcat train: palette " +
                     std::string(render::toString(options.scene.palette)) + ", seed " +
                     std::to_string(options.seed) + ", " + std::to_string(options.scenes) +
                     " scenes of " + std::to_string(options.scene.width) + "x" +
                     std::to_string(options.scene.height) + ", hard-case rate " +
                     formatShort(options.scene.hard_case_rate) + ", segmentation threshold " +
                     formatShort(options.segmentation.threshold) + ", darkening weight " +
                     formatShort(options.segmentation.darkening_weight);
  // Only a choice other than the paper's is named, so the shipped models' files stay as they are.
  if (options.segmentation.shadow_texture > 0) {
    text += ", shadow texture " + formatShort(options.segmentation.shadow_texture);
  }
  if (options.segmentation.closing > 0) {
    text += ", closing " + std::to_string(options.segmentation.closing);
  }
  if (options.color_inputs != vision::ColorInputs::AB) {
    text += ", color inputs " + std::string(vision::toString(options.color_inputs));
  }
  if (!options.photos.empty()) {
    text += ", plus " + std::to_string(options.photos.size()) + " photographs";
    if (!options.photos_source.empty()) text += " of " + options.photos_source;
    text += " weighted " + std::to_string(options.photo_weight);
  }
  return text;
}

}  // namespace

std::optional<Error> PerceptionTrainingOptions::validate() const {
  if (scenes < 16) return Error{ErrorCode::InvalidArgument, "training needs at least 16 scenes"};
  if (photo_weight < 1) {
    return Error{ErrorCode::InvalidArgument, "the photograph weight must be at least 1"};
  }
  if (auto error = scene.validate()) return error;
  if (auto error = segmentation.validate()) return error;
  if (auto error = color.validate()) return error;
  if (auto error = novelty.validate()) return error;
  return shape.validate();
}

namespace detail {

std::vector<TrainingExample> renderExamples(const PerceptionTrainingOptions& options,
                                            const TrainingProgress& progress) {
  std::vector<TrainingExample> examples(options.scenes);
  std::atomic<std::size_t> done{0};
  eval::detail::parallelFor(options.scenes, options.threads, [&](std::size_t i) {
    const render::SceneSpec spec = render::datasetScene(options.seed, i, options.scene);
    const render::RenderedScene scene = render::renderScene(spec);
    TrainingExample& example = examples[i];
    example.color_label = static_cast<int>(spec.color);
    example.shape_label = render::shapeClassOf(spec.kind) == "circular" ? kCircular : kRectangular;
    extractInBothModes(scene.image, options, example);
    if (progress) progress(++done, options.scenes);
  });
  return examples;
}

Result<std::vector<TrainingExample>> photoExamples(const std::vector<io::LabelRow>& photos,
                                                   const PerceptionTrainingOptions& options,
                                                   std::vector<Error>& left_out) {
  std::vector<TrainingExample> examples(photos.size());
  std::vector<std::optional<Error>> unreadable(photos.size());
  eval::detail::parallelFor(photos.size(), options.threads, [&](std::size_t i) {
    auto image = vision::loadColorImage(photos[i].file);
    if (!image) {
      unreadable[i] = image.error();
      return;
    }
    TrainingExample& example = examples[i];
    example.color_label = colorLabelOf(photos[i].color);
    example.shape_label = shapeLabelOf(photos[i].shape);
    extractInBothModes(*image, options, example);
  });
  for (std::size_t i = 0; i < photos.size(); ++i) {
    if (unreadable[i]) return *unreadable[i];
    if (examples[i].color.empty()) {
      left_out.push_back(
          {ErrorCode::NoObject, photos[i].file + ": no object found, left out of training"});
    }
  }
  return examples;
}

Result<PerceptionTrainingResult> trainOnExamples(const std::vector<WeightedExample>& examples,
                                                 const PerceptionTrainingOptions& options) {
  const TrainingRows color = collectRows(
      examples, vision::colorInputCount(options.color_inputs),
      [](const TrainingExample& e) -> const auto& { return e.color; },
      [](const TrainingExample& e) { return e.color_label; });
  const TrainingRows shape = collectRows(
      examples, kShapeInputs, [](const TrainingExample& e) -> const auto& { return e.shape; },
      [](const TrainingExample& e) { return e.shape_label; });
  // Each object once, its two segmentations one group: a photograph weighted 20, or the other
  // segmentation of the same render, would otherwise be its nearest neighbour.
  std::vector<WeightedExample> once;
  std::vector<int> novelty_groups;
  for (std::size_t e = 0; e < examples.size(); ++e) {
    const TrainingExample& example = *examples[e].example;
    once.push_back({&example, 1});
    if (example.color_label < 0) continue;
    novelty_groups.insert(novelty_groups.end(), example.color_novelty.size(), static_cast<int>(e));
  }
  const TrainingRows novelty = collectRows(
      once, vision::colorInputCount(vision::ColorInputs::ABL),
      [](const TrainingExample& e) -> const auto& { return e.color_novelty; },
      [](const TrainingExample& e) { return e.color_label; });
  if (color.inputs.rows < 16 || shape.inputs.rows < 16) {
    return Error{ErrorCode::InvalidInput, "too few training scenes segmented"};
  }
  PerceptionTrainingResult result;
  for (const auto& [example, weight] : examples) result.skipped += example->skipped;
  result.samples = static_cast<std::size_t>(color.inputs.rows);
  auto color_model = learning::MlpClassifier::train("color", {"red", "green", "yellow", "brown"},
                                                    color.inputs, color.labels, options.color);
  if (!color_model) return color_model.error();
  auto novelty_model =
      learning::NoveltyModel::fit(novelty.inputs, novelty.labels, novelty_groups, kColorClasses,
                                  vision::colorNoveltyProjection(), options.novelty);
  if (!novelty_model) return novelty_model.error();
  color_model->setNovelty(std::move(*novelty_model));
  auto shape_model = learning::MlpClassifier::train("shape", {"circular", "rectangular"},
                                                    shape.inputs, shape.labels, options.shape);
  if (!shape_model) return shape_model.error();
  result.color_training_accuracy = trainingAccuracy(*color_model, color.inputs, color.labels);
  result.shape_training_accuracy = trainingAccuracy(*shape_model, shape.inputs, shape.labels);
  result.color = std::move(*color_model);
  result.shape = std::move(*shape_model);
  return result;
}

}  // namespace detail

Result<PerceptionTrainingResult> trainPerceptionModels(const PerceptionTrainingOptions& options,
                                                       const TrainingProgress& progress) {
  if (auto error = options.validate()) return *error;
  std::vector<Error> left_out;
  auto photos = detail::photoExamples(options.photos, options, left_out);
  if (!photos) return photos.error();
  const std::vector<detail::TrainingExample> renders = detail::renderExamples(options, progress);
  std::vector<detail::WeightedExample> examples;
  for (const detail::TrainingExample& example : renders) examples.push_back({&example, 1});
  for (const detail::TrainingExample& example : *photos) {
    examples.push_back({&example, options.photo_weight});
  }
  auto result = detail::trainOnExamples(examples, options);
  if (!result) return result.error();
  for (const detail::TrainingExample& example : *photos) {
    if (example.color.empty()) continue;
    result->color_photos += example.color_label >= 0;
    result->shape_photos += example.shape_label >= 0;
  }
  result->photos_left_out = std::move(left_out);
  const std::string provenance = provenanceOf(options);
  result->color.setProvenance(provenance);
  result->shape.setProvenance(provenance);
  return *result;
}

Result<PerceptionAdaptation> adaptPerceptionModels(learning::MlpClassifier color,
                                                   learning::MlpClassifier shape,
                                                   const std::vector<io::LabelRow>& photos,
                                                   const PerceptionTrainingOptions& options) {
  if (auto error = options.validate()) return *error;
  if (color.novelty() == nullptr) {
    return Error{ErrorCode::InvalidInput,
                 "the color model has no novelty model to adapt: retrain it with hybridcat "
                 "train"};
  }
  PerceptionAdaptation adaptation;
  auto examples = detail::photoExamples(photos, options, adaptation.photos_left_out);
  if (!examples) return examples.error();
  std::vector<detail::WeightedExample> once;
  for (std::size_t i = 0; i < examples->size(); ++i) {
    detail::TrainingExample& example = (*examples)[i];
    if (example.color_novelty.empty()) continue;
    const std::string& name = photos[i].color;
    if (example.color_label < 0) {
      // An earlier adaptation's class, a class named now, or no color to learn.
      const auto& labels = color.labels();
      const auto known = std::find(labels.begin(), labels.end(), name);
      if (known != labels.end()) {
        example.color_label = static_cast<int>(known - labels.begin());
      } else if (options.name_new_colors && !name.empty() && name != "other" &&
                 name != vision::kUnknownValue) {
        auto added = color.addExampleClass(name);
        if (!added) return Error{added.error().code, photos[i].file + ": " + added.error().message};
        example.color_label = *added;
        adaptation.new_colors.push_back(name);
      } else {
        continue;
      }
    }
    once.push_back({&example, 1});
    ++adaptation.photos;
  }
  if (adaptation.photos == 0) {
    return Error{ErrorCode::InvalidInput, "none of the photographs shows an object of a color"};
  }
  const TrainingRows rows = collectRows(
      once, color.novelty()->inputCount(),
      [](const detail::TrainingExample& e) -> const auto& { return e.color_novelty; },
      [](const detail::TrainingExample& e) { return e.color_label; });
  learning::NoveltyModel novelty = *color.novelty();
  if (auto added = novelty.addSiteExamples(rows.inputs, rows.labels, options.novelty.site_scale,
                                           rows.groups);
      !added) {
    return added.error();
  }
  adaptation.examples = static_cast<std::size_t>(rows.inputs.rows);
  color.setNovelty(std::move(novelty));
  std::string provenance = color.provenance();
  provenance += std::string(provenance.empty() ? "" : "; ") + "adapted to " +
                std::to_string(adaptation.photos) + " photographs";
  if (!options.photos_source.empty()) provenance += " of " + options.photos_source;
  color.setProvenance(std::move(provenance));
  adaptation.color = std::move(color);
  adaptation.shape = std::move(shape);
  return adaptation;
}

}  // namespace hybridcat::eval::perception
