#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "hybridcat/eval/perception/confusion_matrix.h"
#include "hybridcat/eval/perception/evaluation.h"

namespace hybridcat::eval::perception {

/// One feature's table: accuracy, recall, precision and support per class, the confusion
/// counts (columns: the classes, then "none") and the rows of classes the networks do not know.
/// A ratio without objects is null.
nlohmann::json confusionToJson(const ConfusionMatrix& matrix);

/// Every image's true classes and answers (null: no answer), with the mask overlap when known.
nlohmann::json answersToJson(const PerceptionEvaluation& evaluation);

/// One row of the paper's tables (section "Feature extraction"): P(Y=c|X=c) and P(X=c|Y=c).
struct PaperTableEntry {
  double recall = 0.0;
  double precision = 0.0;
};
/// The paper's entry for a class (red, green, yellow, brown, circular, rectangular); nothing
/// for a class the paper does not have.
std::optional<PaperTableEntry> paperTableEntry(std::string_view class_name);

}  // namespace hybridcat::eval::perception
