#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/evaluation.h"
#include "hybridcat/eval/perception/training.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::eval::perception {

/// How labeled photographs are cross-validated: what training on them next to the renders
/// buys on pictures the networks have not seen.
struct CrossValidationOptions {
  /// Folds, >= 2 and at most the number of groups (physical objects) in the labels.
  std::size_t folds = 5;
  /// The training recipe of every fold. Its `photos` are ignored: each fold trains on the
  /// labeled photographs outside it.
  PerceptionTrainingOptions training;
  /// How the held-out photographs are perceived.
  vision::PerceptionOptions perception;

  std::optional<Error> validate() const;
};

struct CrossValidation {
  /// Every photograph perceived by the networks of the fold that held it out: trained on the
  /// renders and on the photographs of the other folds. Its answers follow the labels' rows.
  PerceptionEvaluation with_photos;
  /// Every photograph perceived by networks trained on the renders alone, with the same recipe.
  PerceptionEvaluation renders_only;
  std::size_t folds = 0;
  std::size_t groups = 0;
  /// Photographs in which training found no object, with the reason (counted once).
  std::vector<Error> photos_left_out;
};

/// The fold of every row. The rows of one group (io::LabelRow::group, else the row alone) share a
/// fold; groups are dealt to the folds in turn, sorted by color and then by first appearance,
/// so every fold gets its share of each color.
Result<std::vector<std::size_t>> assignFolds(const std::vector<io::LabelRow>& rows,
                                             std::size_t folds);

/// Progress of a cross-validation: the stage ("render and extract", "train and perceive") and
/// how far it is.
using CrossValidationProgress =
    std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

/// Grouped, color-stratified k-fold cross-validation of training on the labeled photographs
/// `rows` (paper: "Feature extraction"; it gives no protocol for its table). The renders'
/// features are extracted once; each fold trains both networks on them and on the other
/// folds' photographs, then perceives its own photographs. Deterministic for given options.
Result<CrossValidation> crossValidatePerception(const std::vector<io::LabelRow>& rows,
                                                const CrossValidationOptions& options,
                                                const CrossValidationProgress& progress = {});

}  // namespace hybridcat::eval::perception
