#include "hybridcat/eval/perception/feature_neighbours.h"

#include <algorithm>
#include <opencv2/ml.hpp>
#include <optional>
#include <string>

namespace hybridcat::eval::perception {
namespace {

std::optional<std::size_t> classIndex(const ConfusionMatrix& matrix, const std::string& label) {
  const auto& classes = matrix.classes();
  const auto found = std::find(classes.begin(), classes.end(), label);
  if (found == classes.end()) return std::nullopt;
  return static_cast<std::size_t>(found - classes.begin());
}

// The k-nearest-neighbour answer of every picture for one channel (0 color, 1 shape), by
// the labels `label_of` gives; std::nullopt for a picture without inputs or neighbours.
std::vector<std::optional<std::size_t>> neighbourAnswers(
    const std::vector<ImageAnswer>& answers,
    const std::vector<std::size_t>& object_of_row,
    std::size_t channel,
    const std::vector<std::optional<std::size_t>>& label_of,
    std::size_t k) {
  const auto has_inputs = [&](std::size_t i) { return answers[i].inputs.size() > channel; };
  std::vector<std::optional<std::size_t>> result(answers.size());
  const std::size_t objects =
      object_of_row.empty() ? 0 : *std::max_element(object_of_row.begin(), object_of_row.end()) + 1;
  for (std::size_t object = 0; object < objects; ++object) {
    cv::Mat samples;
    cv::Mat responses;
    for (std::size_t i = 0; i < answers.size(); ++i) {
      if (object_of_row[i] == object || !has_inputs(i) || !label_of[i]) continue;
      samples.push_back(cv::Mat(answers[i].inputs[channel]).reshape(1, 1));
      responses.push_back(static_cast<float>(*label_of[i]));
    }
    if (samples.empty()) continue;
    auto knn = cv::ml::KNearest::create();
    knn->setIsClassifier(true);
    knn->train(samples, cv::ml::ROW_SAMPLE, responses);
    const int neighbours = static_cast<int>(std::min(k, static_cast<std::size_t>(samples.rows)));
    for (std::size_t i = 0; i < answers.size(); ++i) {
      if (object_of_row[i] != object || !has_inputs(i)) continue;
      const cv::Mat query = cv::Mat(answers[i].inputs[channel]).reshape(1, 1);
      if (query.cols != samples.cols) continue;
      cv::Mat answer;
      knn->findNearest(query, neighbours, answer);
      result[i] = static_cast<std::size_t>(answer.at<float>(0, 0));
    }
  }
  return result;
}

}  // namespace

Result<PerceptionEvaluation> classifyByNeighbours(const PerceptionEvaluation& perceived,
                                                  const std::vector<io::LabelRow>& rows,
                                                  std::size_t k) {
  if (k == 0) return Error{ErrorCode::InvalidArgument, "the neighbour count k must be at least 1"};
  if (perceived.answers.size() != rows.size()) {
    return Error{ErrorCode::InvalidArgument,
                 "the evaluation holds " + std::to_string(perceived.answers.size()) +
                     " answers for " + std::to_string(rows.size()) + " labeled rows"};
  }
  const std::vector<std::size_t> object_of_row = io::objectOfRows(rows);
  PerceptionEvaluation result = perceived;
  result.color = ConfusionMatrix(perceived.color.classes());
  result.shape = ConfusionMatrix(perceived.shape.classes());
  std::vector<std::optional<std::size_t>> color_labels;
  std::vector<std::optional<std::size_t>> shape_labels;
  for (const ImageAnswer& answer : perceived.answers) {
    color_labels.push_back(classIndex(result.color, answer.color));
    shape_labels.push_back(classIndex(result.shape, answer.shape));
  }
  const auto colors = neighbourAnswers(perceived.answers, object_of_row, 0, color_labels, k);
  const auto shapes = neighbourAnswers(perceived.answers, object_of_row, 1, shape_labels, k);
  for (std::size_t i = 0; i < result.answers.size(); ++i) {
    ImageAnswer& answer = result.answers[i];
    answer.color_answer = colors[i] ? result.color.classes().at(*colors[i]) : std::string();
    answer.shape_answer = shapes[i] ? result.shape.classes().at(*shapes[i]) : std::string();
    if (!answer.color.empty()) result.color.add(answer.color, colors[i]);
    if (!answer.shape.empty()) result.shape.add(answer.shape, shapes[i]);
  }
  return result;
}

}  // namespace hybridcat::eval::perception
