#include "hybridcat/eval/perception/cross_validation.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "training_examples.h"

namespace hybridcat::eval::perception {
namespace {

constexpr std::string_view kExtractStage = "render and extract";
constexpr std::string_view kTrainStage = "train and perceive";

// Perceives `rows` with the networks of `models`.
Result<PerceptionEvaluation> perceiveWith(const PerceptionTrainingResult& models,
                                          const std::vector<io::LabelRow>& rows,
                                          const CrossValidationOptions& options) {
  auto perception = vision::Perception::paper(models.color, models.shape, options.perception);
  if (!perception) return perception.error();
  return evaluatePerception(*perception, rows.size(), labeledFiles(rows), options.training.threads);
}

Error tooFewFolds() {
  return {ErrorCode::InvalidArgument, "cross-validation needs at least 2 folds"};
}

// The groups of a labels file in order of first appearance (a row without a group is a group
// of its own): each group's color (that of its first row) and each row's group.
struct Groups {
  std::vector<std::string> colors;
  std::vector<std::size_t> of_row;
};

Groups groupsOf(const std::vector<io::LabelRow>& rows) {
  Groups groups;
  groups.of_row = io::objectOfRows(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (groups.of_row[i] == groups.colors.size()) groups.colors.push_back(rows[i].color);
  }
  return groups;
}

}  // namespace

std::optional<Error> CrossValidationOptions::validate() const {
  if (folds < 2) return tooFewFolds();
  if (auto error = training.validate()) return error;
  return perception.validate();
}

Result<std::vector<std::size_t>> assignFolds(const std::vector<io::LabelRow>& rows,
                                             std::size_t folds) {
  if (folds < 2) return tooFewFolds();
  const Groups groups = groupsOf(rows);
  const std::vector<std::string>& group_colors = groups.colors;
  const std::vector<std::size_t>& group_of_row = groups.of_row;
  if (group_colors.size() < folds) {
    const std::size_t objects = group_colors.size();
    return Error{ErrorCode::InvalidArgument,
                 "the labels show " + std::to_string(objects) +
                     (objects == 1 ? " object (group)" : " objects (groups)") + ", too few for " +
                     std::to_string(folds) + " folds"};
  }
  std::vector<std::size_t> order(group_colors.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return group_colors[a] < group_colors[b]; });
  std::vector<std::size_t> fold_of_group(group_colors.size());
  for (std::size_t k = 0; k < order.size(); ++k) fold_of_group[order[k]] = k % folds;
  std::vector<std::size_t> fold_of_row(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) fold_of_row[i] = fold_of_group[group_of_row[i]];
  return fold_of_row;
}

Result<CrossValidation> crossValidatePerception(const std::vector<io::LabelRow>& rows,
                                                const CrossValidationOptions& options,
                                                const CrossValidationProgress& progress) {
  if (auto error = options.validate()) return *error;
  auto folds = assignFolds(rows, options.folds);
  if (!folds) return folds.error();
  CrossValidation result;
  result.folds = options.folds;
  result.groups = groupsOf(rows).colors.size();
  auto photos = detail::photoExamples(rows, options.training, result.photos_left_out);
  if (!photos) return photos.error();
  const std::vector<detail::TrainingExample> renders =
      detail::renderExamples(options.training, [&](std::size_t done, std::size_t total) {
        if (progress) progress(kExtractStage, done, total);
      });
  std::vector<detail::WeightedExample> render_examples;
  for (const detail::TrainingExample& example : renders) render_examples.push_back({&example, 1});

  const std::size_t steps = options.folds + 1;
  auto baseline = detail::trainOnExamples(render_examples, options.training);
  if (!baseline) return baseline.error();
  auto renders_only = perceiveWith(*baseline, rows, options);
  if (!renders_only) return renders_only.error();
  result.renders_only = std::move(*renders_only);
  if (progress) progress(kTrainStage, 1, steps);

  std::vector<std::size_t> answer_rows;  // the labels row of each answer, fold by fold
  for (std::size_t fold = 0; fold < options.folds; ++fold) {
    std::vector<detail::WeightedExample> examples = render_examples;
    std::vector<io::LabelRow> held_out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if ((*folds)[i] == fold) {
        held_out.push_back(rows[i]);
        answer_rows.push_back(i);
      } else {
        examples.push_back({&(*photos)[i], options.training.photo_weight});
      }
    }
    auto models = detail::trainOnExamples(examples, options.training);
    if (!models) return models.error();
    auto evaluation = perceiveWith(*models, held_out, options);
    if (!evaluation) return evaluation.error();
    if (fold == 0) {
      result.with_photos = std::move(*evaluation);
    } else {
      result.with_photos.merge(*evaluation);
    }
    if (progress) progress(kTrainStage, fold + 2, steps);
  }
  // The folds' answers, put back in the order of the labels file.
  std::vector<ImageAnswer> in_row_order(rows.size());
  for (std::size_t k = 0; k < answer_rows.size(); ++k) {
    in_row_order[answer_rows[k]] = std::move(result.with_photos.answers[k]);
  }
  result.with_photos.answers = std::move(in_row_order);
  return result;
}

}  // namespace hybridcat::eval::perception
