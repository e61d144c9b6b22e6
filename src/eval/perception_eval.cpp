#include "hybridcat/eval/perception_eval.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "hybridcat/render/dataset.h"
#include "hybridcat/vision/image_input.h"
#include "parallel_for.h"

namespace hybridcat::eval {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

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
    return labeled;
  };
}

Result<std::vector<LabelRow>> readLabelsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::IoError, path + ": cannot open the labels file"};
  std::string line;
  if (!std::getline(in, line)) return Error{ErrorCode::ParseError, path + ": the file is empty"};
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    return std::nullopt;
  };
  const auto file = column("file");
  const auto color = column("color");
  const auto shape = column("shape");
  const auto mask = column("mask");
  if (!file || !color || !shape) {
    return Error{ErrorCode::ParseError,
                 path + ":1: the header must name the columns file, color and shape"};
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<LabelRow> rows;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = splitCsv(line);
    const std::size_t needed = std::max({*file, *color, *shape}) + 1;
    if (fields.size() < needed) {
      return Error{ErrorCode::ParseError, path + ":" + std::to_string(number) + ": expected " +
                                              std::to_string(header.size()) + " fields, got " +
                                              std::to_string(fields.size())};
    }
    LabelRow row;
    const std::filesystem::path image(fields[*file]);
    row.file = (image.is_absolute() ? image : base / image).string();
    row.color = fields[*color];
    row.shape = fields[*shape];
    if (mask && *mask < fields.size() && !fields[*mask].empty()) {
      const std::filesystem::path mask_file(fields[*mask]);
      row.mask = (mask_file.is_absolute() ? mask_file : base / mask_file).string();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

LabeledImageSource labeledFiles(std::vector<LabelRow> rows) {
  return [rows = std::move(rows)](std::size_t index) {
    const LabelRow& row = rows.at(index);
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
    std::string color;
    std::string shape;
    std::optional<std::size_t> color_answer;
    std::optional<std::size_t> shape_answer;
    std::optional<Error> failure;
    std::optional<double> iou;
    bool competing = false;
  };
  std::vector<Outcome> outcomes(count);
  std::atomic<std::size_t> done{0};
  detail::parallelFor(count, threads, [&](std::size_t i) {
    Outcome& outcome = outcomes[i];
    const LabeledImage labeled = source(i);
    outcome.color = labeled.color;
    outcome.shape = labeled.shape;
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
  const knowledge::Schema& schema = perception.schema();
  PerceptionEvaluation evaluation;
  evaluation.color = ConfusionMatrix(schema.feature(0).characteristics);
  evaluation.shape = ConfusionMatrix(schema.feature(1).characteristics);
  evaluation.images = count;
  for (Outcome& outcome : outcomes) {
    if (outcome.failure) evaluation.failures.push_back(*outcome.failure);
    if (!outcome.color.empty()) evaluation.color.add(outcome.color, outcome.color_answer);
    if (!outcome.shape.empty()) evaluation.shape.add(outcome.shape, outcome.shape_answer);
    if (outcome.iou) evaluation.mask_iou.push_back(*outcome.iou);
    if (outcome.competing) ++evaluation.competing;
  }
  return evaluation;
}

}  // namespace hybridcat::eval
