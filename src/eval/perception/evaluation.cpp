#include "hybridcat/eval/perception/evaluation.h"

#include <algorithm>
#include <atomic>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "../parallel_for.h"
#include "hybridcat/eval/statistics.h"
#include "hybridcat/render/dataset.h"
#include "hybridcat/vision/image_input.h"

namespace hybridcat::eval::perception {
namespace {

std::optional<std::size_t> predictedClass(const std::vector<double>& percentages) {
  if (percentages.empty()) return std::nullopt;
  return static_cast<std::size_t>(std::max_element(percentages.begin(), percentages.end()) -
                                  percentages.begin());
}

}  // namespace

LabeledImageSource renderedImages(std::uint64_t seed,
                                  const render::SceneOptions& options,
                                  bool with_other) {
  return [seed, options, with_other](std::size_t index) {
    const render::SceneSpec spec = render::datasetScene(seed, index, options, with_other);
    render::RenderedScene scene = render::renderScene(spec);
    LabeledImage labeled;
    labeled.name = "render " + std::to_string(index);
    labeled.image = std::move(scene.image);
    labeled.true_mask = std::move(scene.mask);
    labeled.color = std::string(render::toString(spec.color));
    labeled.shape = std::string(render::shapeClassOf(spec.kind));
    labeled.color_detail = spec.color_range;
    return labeled;
  };
}

LabeledImageSource labeledFiles(std::vector<io::LabelRow> rows) {
  return [rows = std::move(rows)](std::size_t index) {
    const io::LabelRow& row = rows.at(index);
    LabeledImage labeled;
    labeled.name = row.file;
    labeled.color = row.color;
    labeled.shape = row.shape;
    auto image = vision::loadColorImage(row.file);
    if (!image) {
      labeled.unreadable = image.error();
      return labeled;
    }
    labeled.image = std::move(*image);
    if (!row.mask.empty()) labeled.true_mask = cv::imread(row.mask, cv::IMREAD_GRAYSCALE);
    return labeled;
  };
}

void PerceptionEvaluation::merge(const PerceptionEvaluation& other) {
  color.merge(other.color);
  shape.merge(other.shape);
  images += other.images;
  failures.insert(failures.end(), other.failures.begin(), other.failures.end());
  mask_iou.insert(mask_iou.end(), other.mask_iou.begin(), other.mask_iou.end());
  competing += other.competing;
  answers.insert(answers.end(), other.answers.begin(), other.answers.end());
}

namespace {

// A known label answered with another class, or not at all.
bool misread(const std::string& label, const std::string& answer, const ConfusionMatrix& known) {
  const auto& classes = known.classes();
  return std::find(classes.begin(), classes.end(), label) != classes.end() && answer != label;
}

}  // namespace

bool ImageAnswer::colorMisread(const ConfusionMatrix& known) const {
  return misread(color, color_answer, known);
}

bool ImageAnswer::shapeMisread(const ConfusionMatrix& known) const {
  return misread(shape, shape_answer, known);
}

std::optional<MaskOverlapSummary> summariseMaskOverlap(const std::vector<double>& mask_iou) {
  if (mask_iou.empty()) return std::nullopt;
  const auto good =
      std::count_if(mask_iou.begin(), mask_iou.end(), [](double v) { return v >= 0.9; });
  return MaskOverlapSummary{quantile(mask_iou, 0.5), quantile(mask_iou, 0.1),
                            static_cast<double>(good) / static_cast<double>(mask_iou.size())};
}

double maskIou(const cv::Mat& a, const cv::Mat& b) {
  const double both = cv::countNonZero(a & b);
  const double either = cv::countNonZero(a | b);
  return either == 0 ? 1.0 : both / either;
}

PerceptionEvaluation evaluatePerception(const vision::Perception& perception,
                                        std::size_t count,
                                        const LabeledImageSource& source,
                                        std::size_t threads,
                                        const EvaluationProgress& progress) {
  struct Outcome {
    std::string name;
    std::string color;
    std::string shape;
    std::optional<std::size_t> color_answer;
    std::optional<std::size_t> shape_answer;
    std::optional<Error> failure;
    std::optional<double> iou;
    bool competing = false;
    std::vector<std::vector<float>> inputs;
    std::optional<double> color_novelty;
    std::string color_detail;
  };
  std::vector<Outcome> outcomes(count);
  std::atomic<std::size_t> done{0};
  detail::parallelFor(count, threads, [&](std::size_t i) {
    Outcome& outcome = outcomes[i];
    const LabeledImage labeled = source(i);
    outcome.name = labeled.name;
    outcome.color = labeled.color;
    outcome.shape = labeled.shape;
    outcome.color_detail = labeled.color_detail;
    if (labeled.unreadable) {
      outcome.failure = labeled.unreadable;
    } else {
      auto percept = perception.perceive(labeled.image, labeled.name);
      if (!percept) {
        outcome.failure = percept.error();
      } else {
        outcome.color_answer = predictedClass(percept->percentages.at(0));
        outcome.shape_answer = predictedClass(percept->percentages.at(1));
        outcome.competing = percept->segmentation.competing > 0;
        outcome.color_novelty = percept->novelty.at(0);
        outcome.inputs = std::move(percept->inputs);
        if (!labeled.true_mask.empty()) {
          // Compared at the working resolution, where the mask was found.
          cv::Mat truth;
          cv::resize(labeled.true_mask, truth, percept->segmentation.mask.size(), 0, 0,
                     cv::INTER_AREA);
          outcome.iou = maskIou(percept->segmentation.mask, truth > 127);
        }
      }
    }
    if (progress) progress(++done, count);
  });
  const Schema& schema = perception.schema();
  PerceptionEvaluation evaluation;
  evaluation.color = ConfusionMatrix(schema.feature(0).characteristics);
  evaluation.shape = ConfusionMatrix(schema.feature(1).characteristics);
  evaluation.images = count;
  const auto name_of = [](const ConfusionMatrix& matrix, std::optional<std::size_t> answer) {
    return answer ? matrix.classes().at(*answer) : std::string();
  };
  evaluation.answers.reserve(count);
  for (Outcome& outcome : outcomes) {
    evaluation.answers.push_back({outcome.name, outcome.color, outcome.shape,
                                  name_of(evaluation.color, outcome.color_answer),
                                  name_of(evaluation.shape, outcome.shape_answer), outcome.iou,
                                  outcome.color_novelty, std::move(outcome.color_detail),
                                  std::move(outcome.inputs)});
    if (outcome.failure) evaluation.failures.push_back(*outcome.failure);
    if (!outcome.color.empty()) evaluation.color.add(outcome.color, outcome.color_answer);
    if (!outcome.shape.empty()) evaluation.shape.add(outcome.shape, outcome.shape_answer);
    if (outcome.iou) evaluation.mask_iou.push_back(*outcome.iou);
    if (outcome.competing) ++evaluation.competing;
  }
  return evaluation;
}

}  // namespace hybridcat::eval::perception
