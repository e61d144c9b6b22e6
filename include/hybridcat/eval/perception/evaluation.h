#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/confusion_matrix.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::eval::perception {

/// One image with what it shows: the true color and shape class names and, for renders, the
/// true object mask (empty for photographs).
struct LabeledImage {
  std::string name;
  cv::Mat image;
  std::string color;
  std::string shape;
  cv::Mat true_mask;
  /// For renders, the color range or survey name the object's color came from ("orange",
  /// "pale green"); empty for photographs.
  std::string color_detail;
  /// Set when the image could not be read; the labels still count it as unanswered.
  std::optional<Error> unreadable;
};

/// Image `index` of a labeled set.
using LabeledImageSource = std::function<LabeledImage(std::size_t index)>;

/// The labeled renders of render::datasetScene(seed, index, options, with_other).
LabeledImageSource renderedImages(std::uint64_t seed,
                                  const render::SceneOptions& options,
                                  bool with_other = false);

/// The images of a labels file, loaded one at a time.
LabeledImageSource labeledFiles(std::vector<io::LabelRow> rows);

/// What perception answered for one image, next to its labels.
struct ImageAnswer {
  std::string name;
  std::string color;         ///< the label
  std::string shape;         ///< the label
  std::string color_answer;  ///< the class with the highest percentage; empty: no answer
  std::string shape_answer;
  std::optional<double> mask_iou;  ///< when the image has a true mask and an answer
  /// How unlike the color model's training data the object is (vision::Percept::novelty),
  /// when the model has a novelty model and there is an answer.
  std::optional<double> color_novelty;
  std::string color_detail;  ///< LabeledImage::color_detail
  /// The classifier inputs of each feature channel (color, shape) that gave the answers; empty
  /// without an answer.
  std::vector<std::vector<float>> inputs;

  /// Whether an answer differs from a label of a known class (an unknown color such as
  /// "other" has no right answer).
  bool colorMisread(const ConfusionMatrix& known) const;
  bool shapeMisread(const ConfusionMatrix& known) const;
};

/// What perception got right on a labeled set.
struct PerceptionEvaluation {
  ConfusionMatrix color;
  ConfusionMatrix shape;
  std::size_t images = 0;
  /// Images perception could not answer (unreadable, no object), with the reason.
  std::vector<Error> failures;
  /// Intersection over union of found and true mask, for images that have a true mask.
  std::vector<double> mask_iou;
  /// Images where other object-like regions competed with the chosen one.
  std::size_t competing = 0;
  /// Every image's answers, in the order of the source.
  std::vector<ImageAnswer> answers;

  /// Adds the tallies of an evaluation of other images (e.g. another cross-validation fold).
  void merge(const PerceptionEvaluation& other);
};

using EvaluationProgress = std::function<void(std::size_t, std::size_t)>;

/// Perceives `count` images of `source` on `threads` threads (0: every core) and tallies the
/// answers (argmax of each feature's percentages) against the labels.
PerceptionEvaluation evaluatePerception(const vision::Perception& perception,
                                        std::size_t count,
                                        const LabeledImageSource& source,
                                        std::size_t threads = 0,
                                        const EvaluationProgress& progress = {});

/// How well the segmentation found the true masks of the images that have one.
struct MaskOverlapSummary {
  double median = 0.0;
  double p10 = 0.0;                 ///< 10th percentile
  double share_at_least_0_9 = 0.0;  ///< images whose overlap is at least 0.9, in [0, 1]
};
/// The summary of mask_iou; nothing when no image had a true mask (photographs).
std::optional<MaskOverlapSummary> summariseMaskOverlap(const std::vector<double>& mask_iou);

/// Intersection over union of two CV_8U masks of equal size (1 for two empty masks).
double maskIou(const cv::Mat& a, const cv::Mat& b);

}  // namespace hybridcat::eval::perception
