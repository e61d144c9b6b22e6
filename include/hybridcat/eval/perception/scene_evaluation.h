#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/evaluation.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/render/dataset.h"
#include "hybridcat/render/table_scene.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::eval::perception {

/// Held-out table scenes to measure multi-object perception on (docs/perception.md, P14).
struct SceneEvaluationOptions {
  std::uint64_t seed = render::kHeldOutSeed;
  std::size_t scenes = 200;
  render::TableSceneOptions table;
  /// A found object matches a true one when the intersection over union of their masks is
  /// at least this (each true object matches at most one found, and the other way round).
  double min_iou = 0.5;
  std::size_t threads = 0;  ///< 0: every core
};

/// Why a true object matched no found one.
enum class Miss {
  None,     ///< it was found
  Merged,   ///< most of it lies in a found object that holds most of another true object too
  Partial,  ///< a found object holds at least a tenth of it, but overlaps it too little
  Missed    ///< no found object holds a tenth of it
};
std::string_view toString(Miss miss);

/// One true object of a scene and what perception made of it.
struct SceneObjectAnswer {
  std::size_t scene = 0;
  std::size_t object = 0;  ///< its place in the scene's drawing order
  std::size_t objects_in_scene = 0;
  render::Placement placement = render::Placement::Apart;
  std::string color;  ///< true labels
  std::string shape;
  double visible = 1.0;      ///< share of the object's own area that is not hidden
  bool found = false;        ///< a found object matches it
  Miss miss = Miss::None;    ///< why it was not found
  double iou = 0.0;          ///< of the match, or the best overlap with any found object
  std::string answer_color;  ///< argmax of the percentages (empty when not found)
  std::string answer_shape;
  bool color_unknown = false;  ///< the color channel called it unknown
};

/// Tallies of a group of true objects (all, or those of one placement or scene size).
struct DetectionTally {
  std::size_t objects = 0;  ///< true objects
  std::size_t found = 0;    ///< of them matched
  std::size_t merged = 0;   ///< of the others: why they were not (Miss)
  std::size_t partial = 0;
  std::size_t missed = 0;
  std::size_t color_right = 0;  ///< of the matched: argmax color right
  std::size_t shape_right = 0;
  std::size_t color_unknown = 0;  ///< of the matched: called unknown

  double recall() const;
  double colorAccuracy() const;
  double shapeAccuracy() const;
};

struct SceneEvaluation {
  std::size_t scenes = 0;
  std::size_t detections = 0;        ///< objects perception reported
  std::size_t false_detections = 0;  ///< of them matching no true object
  /// Found objects whose outline is far from convex (solidity below
  /// vision::kSeveralObjectsSolidity): possibly several objects, or one partly hidden.
  std::size_t several_suspected = 0;
  std::vector<Error> failures;  ///< scenes perception could not answer
  /// Every true object, scene by scene in drawing order.
  std::vector<SceneObjectAnswer> answers;
  /// Scenes with a missed object or a false detection, in order.
  std::vector<std::size_t> scenes_with_errors;

  double precision() const;
  DetectionTally tally() const;
  DetectionTally tally(render::Placement placement) const;
  /// True objects in scenes of `objects` objects.
  DetectionTally tallyOfSize(std::size_t objects) const;
  /// Precision among scenes of `objects` objects.
  double precisionOfSize(std::size_t objects) const;

  /// Per scene size, the detections and false detections (index: objects in the scene).
  std::vector<std::size_t> detections_by_size;
  std::vector<std::size_t> false_by_size;
};

/// Renders `options.scenes` table scenes, perceives every object of each
/// (Perception::perceiveAll) and matches them to the true visible masks, compared in the
/// segmentation's working image.
SceneEvaluation evaluateScenes(const vision::Perception& perception,
                               const SceneEvaluationOptions& options,
                               const EvaluationProgress& progress = {});

/// One labeled object of a picture of a table: its labels, its true visible mask's file (8-bit,
/// the picture's size, nonzero on the object) and how it lies.
struct LabeledObject {
  std::string color;
  std::string shape;
  std::string mask;
  render::Placement placement = render::Placement::Apart;
};

/// A picture of a table and its labeled objects.
struct LabeledScene {
  std::string file;
  std::vector<LabeledObject> objects;
};

/// The pictures of a labels file (`hybridcat render --max-objects` writes one, a person can
/// draw the masks of their own tables): the rows of one file are its objects, in order. Every
/// row needs a mask; a placement, when given, must be one of Placement's names (none:
/// apart). The error names the row's picture.
Result<std::vector<LabeledScene>> labeledScenes(const std::vector<io::LabelRow>& rows);

/// evaluateScenes() on labeled pictures: each object's visible share counts as 1, as the
/// masks are what is visible. An unreadable picture or mask, or a mask of another size than its
/// picture, is an error naming it.
Result<SceneEvaluation> evaluateLabeledScenes(const vision::Perception& perception,
                                              const std::vector<LabeledScene>& scenes,
                                              double min_iou,
                                              std::size_t threads = 0,
                                              const EvaluationProgress& progress = {});

}  // namespace hybridcat::eval::perception
