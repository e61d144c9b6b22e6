#pragma once

// The steps of training the perception networks, apart, so that cross-validation extracts the
// features of the renders and photographs once and trains one pair of networks per fold.

#include <cstddef>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/training.h"
#include "hybridcat/io/labels_csv.h"

namespace hybridcat::eval::perception::detail {

/// The feature vectors of one training image.
struct TrainingExample {
  /// One vector per segmentation mode that found the object.
  std::vector<std::vector<float>> color;
  std::vector<std::vector<float>> shape;
  /// The color inputs with lightness (ColorInputs::ABL), one per vector of `color`: what the
  /// novelty model measures.
  std::vector<std::vector<float>> color_novelty;
  /// Class index in the network's label order; -1 when the label is not one of its classes
  /// (a photograph of an "other" color still trains the shape network).
  int color_label = -1;
  int shape_label = -1;
  std::size_t skipped = 0;  ///< segmentation modes that found no object
};

/// The examples of the training renders of `options`, in scene order.
std::vector<TrainingExample> renderExamples(const PerceptionTrainingOptions& options,
                                            const TrainingProgress& progress);

/// The examples of labeled photographs, in row order. An unreadable photograph is an error
/// naming it; one in which neither segmentation mode finds an object is kept without vectors
/// and reported in `left_out`.
Result<std::vector<TrainingExample>> photoExamples(const std::vector<io::LabelRow>& photos,
                                                   const PerceptionTrainingOptions& options,
                                                   std::vector<Error>& left_out);

/// An example and how many times its vectors count.
struct WeightedExample {
  const TrainingExample* example;
  std::size_t weight;
};

/// Trains both networks on the examples, in the given order; the result's provenance is left
/// for the caller to set.
Result<PerceptionTrainingResult> trainOnExamples(const std::vector<WeightedExample>& examples,
                                                 const PerceptionTrainingOptions& options);

}  // namespace hybridcat::eval::perception::detail
