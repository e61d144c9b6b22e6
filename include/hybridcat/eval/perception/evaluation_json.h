#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "hybridcat/eval/perception/confusion_matrix.h"
#include "hybridcat/eval/perception/cross_validation.h"
#include "hybridcat/eval/perception/evaluation.h"

namespace hybridcat::eval::perception {

/// One feature's table: accuracy, recall, precision and support per class, the confusion
/// counts (columns: the classes, then "none") and the rows of classes the networks do not know.
/// A ratio without objects is null.
nlohmann::json confusionToJson(const ConfusionMatrix& matrix);

/// Every image's true classes and answers (null: no answer), with the mask overlap when known.
nlohmann::json answersToJson(const PerceptionEvaluation& evaluation);
/// The open-set trade-off (open_set.h) at the default limits, and per color at `limit`.
nlohmann::json openSetToJson(const PerceptionEvaluation& evaluation, double limit);

/// What was evaluated, as the documents below name it.
struct EvaluatedImages {
  std::string mode;                   ///< the segmentation mode
  std::string source;                 ///< "renders", or the labels file
  std::optional<std::uint64_t> seed;  ///< of the renders
  std::string palette;                ///< of the renders (or of the training renders)
  std::size_t neighbours = 0;         ///< k of the nearest-pictures comparison, 0: none
};

/// What `hybridcat perception-eval --json` prints (without its provenance): both features'
/// tables, the models' provenance, the failures, the mask overlap, every image's answers, and,
/// when `neighbours` is given, the nearest-pictures comparison's tables and answers.
nlohmann::json evaluationDocument(const PerceptionEvaluation& evaluation,
                                  const vision::Perception& perception,
                                  const EvaluatedImages& images,
                                  const PerceptionEvaluation* neighbours = nullptr);

/// What `hybridcat perception-eval --cross-validate K --json` prints (without its provenance):
/// the tables trained with the photographs and with renders only, the training recipe, the
/// failures and every image's answers under both.
nlohmann::json crossValidationDocument(const CrossValidation& result,
                                       const CrossValidationOptions& options,
                                       const EvaluatedImages& images,
                                       std::size_t image_count);

/// One row of the paper's tables (section "Feature extraction"): P(Y=c|X=c) and P(X=c|Y=c).
struct PaperTableEntry {
  double recall = 0.0;
  double precision = 0.0;
};
/// The paper's entry for a class (red, green, yellow, brown, circular, rectangular); nothing
/// for a class the paper does not have.
std::optional<PaperTableEntry> paperTableEntry(std::string_view class_name);

}  // namespace hybridcat::eval::perception
