#include "hybridcat/eval/perception/scene_evaluation.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "../parallel_for.h"
#include "hybridcat/vision/image_input.h"

namespace hybridcat::eval::perception {
namespace {

double share(std::size_t part, std::size_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

std::string argmaxLabel(const std::vector<double>& percentages,
                        const std::vector<std::string>& labels) {
  const auto best = std::max_element(percentages.begin(), percentages.end());
  return labels.at(static_cast<std::size_t>(std::distance(percentages.begin(), best)));
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  const double both = cv::countNonZero(a & b);
  const double either = cv::countNonZero(a | b);
  return either == 0 ? 0.0 : both / either;
}

struct SceneResult {
  std::vector<SceneObjectAnswer> answers;
  std::size_t detections = 0;
  std::size_t false_detections = 0;
  std::size_t several_suspected = 0;
  std::optional<Error> failure;
};

// Perceives every object of `image` and matches them to the true masks (full size, one per
// entry of result.answers, which hold the true labels), compared in the segmentation's
// working image.
void matchObjects(const vision::Perception& perception,
                  const cv::Mat& image,
                  const std::vector<cv::Mat>& masks,
                  double min_iou,
                  const std::string& name,
                  SceneResult& result) {
  auto percepts = perception.perceiveAll(image, name);
  if (!percepts) {
    result.failure = percepts.error();
    return;
  }
  result.detections = percepts->size();
  const cv::Size working = percepts->front().segmentation.mask.size();
  // The true masks in the working image, where the found ones are.
  std::vector<cv::Mat> truth;
  for (const cv::Mat& mask : masks) {
    cv::Mat small;
    cv::resize(mask, small, working, 0, 0, cv::INTER_AREA);
    truth.push_back(small > 127);
  }
  struct Pair {
    double iou;
    std::size_t truth;
    std::size_t found;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    for (std::size_t f = 0; f < percepts->size(); ++f) {
      const double overlap = iou(truth[t], (*percepts)[f].segmentation.mask);
      result.answers[t].iou = std::max(result.answers[t].iou, overlap);
      if (overlap >= min_iou) pairs.push_back({overlap, t, f});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
  std::vector<bool> truth_used(truth.size(), false);
  std::vector<bool> found_used(percepts->size(), false);
  const auto& channels = perception.channels();
  for (const Pair& pair : pairs) {
    if (truth_used[pair.truth] || found_used[pair.found]) continue;
    truth_used[pair.truth] = true;
    found_used[pair.found] = true;
    const vision::Percept& percept = (*percepts)[pair.found];
    SceneObjectAnswer& answer = result.answers[pair.truth];
    answer.found = true;
    answer.iou = pair.iou;
    answer.answer_color =
        argmaxLabel(percept.percentages.at(0), channels.at(0).classifier.labels());
    answer.answer_shape =
        argmaxLabel(percept.percentages.at(1), channels.at(1).classifier.labels());
    answer.color_unknown = percept.unknown.at(0);
  }
  // Why the unmatched true objects were missed, by the share of each that found objects hold.
  auto held = [&](std::size_t f, std::size_t t) {
    const double area = cv::countNonZero(truth[t]);
    return area == 0 ? 0.0 : cv::countNonZero(truth[t] & (*percepts)[f].segmentation.mask) / area;
  };
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (truth_used[t]) continue;
    SceneObjectAnswer& answer = result.answers[t];
    double most = 0.0;
    bool merged = false;
    for (std::size_t f = 0; f < percepts->size(); ++f) {
      const double share = held(f, t);
      most = std::max(most, share);
      for (std::size_t other = 0; other < truth.size() && share > 0.5; ++other) {
        merged = merged || (other != t && held(f, other) > 0.5);
      }
    }
    answer.miss = merged ? Miss::Merged : most >= 0.1 ? Miss::Partial : Miss::Missed;
  }
  for (std::size_t f = 0; f < percepts->size(); ++f) {
    if (!found_used[f]) ++result.false_detections;
    if ((*percepts)[f].segmentation.solidity < vision::kSeveralObjectsSolidity) {
      ++result.several_suspected;
    }
  }
}

SceneResult evaluateScene(const vision::Perception& perception,
                          const SceneEvaluationOptions& options,
                          std::size_t index) {
  const render::TableSceneSpec spec = render::tableDatasetScene(options.seed, index, options.table);
  const render::RenderedObjects rendered = render::renderTableScene(spec);
  SceneResult result;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    SceneObjectAnswer answer;
    answer.scene = index;
    answer.object = i;
    answer.objects_in_scene = spec.objects.size();
    answer.placement = spec.placements[i];
    answer.color = render::toString(spec.objects[i].color);
    answer.shape = render::shapeClassOf(spec.objects[i].kind);
    result.answers.push_back(std::move(answer));
  }
  matchObjects(perception, rendered.image, rendered.masks, options.min_iou,
               "scene " + std::to_string(index), result);
  if (result.failure) return result;
  // The visible share of each object: its visible pixels over the area of its outline.
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    std::vector<cv::Point2f> outline;
    for (const cv::Point2d& p : render::objectOutline(spec.objects[i])) outline.emplace_back(p);
    const double whole = cv::contourArea(outline);
    result.answers[i].visible =
        whole == 0 ? 0.0 : std::min(1.0, cv::countNonZero(rendered.masks[i]) / whole);
  }
  return result;
}

constexpr EnumNames<Miss, 4> kMissNames{"miss",
                                        {{{Miss::None, "none"},
                                          {Miss::Merged, "merged"},
                                          {Miss::Partial, "partial"},
                                          {Miss::Missed, "missed"}}}};

}  // namespace

std::string_view toString(Miss miss) { return kMissNames.name(miss); }

double DetectionTally::recall() const { return share(found, objects); }
double DetectionTally::colorAccuracy() const { return share(color_right, found); }
double DetectionTally::shapeAccuracy() const { return share(shape_right, found); }

double SceneEvaluation::precision() const {
  return share(detections - false_detections, detections);
}

namespace {
template <typename Keep>
DetectionTally tallyOf(const std::vector<SceneObjectAnswer>& answers, Keep keep) {
  DetectionTally tally;
  for (const SceneObjectAnswer& answer : answers) {
    if (!keep(answer)) continue;
    ++tally.objects;
    tally.merged += answer.miss == Miss::Merged;
    tally.partial += answer.miss == Miss::Partial;
    tally.missed += answer.miss == Miss::Missed;
    if (!answer.found) continue;
    ++tally.found;
    tally.color_right += answer.answer_color == answer.color;
    tally.shape_right += answer.answer_shape == answer.shape;
    tally.color_unknown += answer.color_unknown;
  }
  return tally;
}
}  // namespace

DetectionTally SceneEvaluation::tally() const {
  return tallyOf(answers, [](const SceneObjectAnswer&) { return true; });
}

DetectionTally SceneEvaluation::tally(render::Placement placement) const {
  return tallyOf(answers, [&](const SceneObjectAnswer& a) { return a.placement == placement; });
}

DetectionTally SceneEvaluation::tallyOfSize(std::size_t objects) const {
  return tallyOf(answers,
                 [&](const SceneObjectAnswer& a) { return a.objects_in_scene == objects; });
}

double SceneEvaluation::precisionOfSize(std::size_t objects) const {
  if (objects >= detections_by_size.size()) return 0.0;
  return share(detections_by_size[objects] - false_by_size[objects], detections_by_size[objects]);
}

namespace {

// The scenes' results in one evaluation; `max_objects` bounds the scene sizes tallied.
SceneEvaluation collect(std::vector<SceneResult>& results, std::size_t max_objects) {
  SceneEvaluation evaluation;
  evaluation.scenes = results.size();
  const std::size_t sizes = max_objects + 1;
  evaluation.detections_by_size.assign(sizes, 0);
  evaluation.false_by_size.assign(sizes, 0);
  for (std::size_t scene = 0; scene < results.size(); ++scene) {
    SceneResult& result = results[scene];
    const std::size_t size = result.answers.size();
    evaluation.detections += result.detections;
    evaluation.false_detections += result.false_detections;
    evaluation.several_suspected += result.several_suspected;
    if (size < sizes) {
      evaluation.detections_by_size[size] += result.detections;
      evaluation.false_by_size[size] += result.false_detections;
    }
    if (result.failure) evaluation.failures.push_back(*result.failure);
    const bool missed = std::any_of(result.answers.begin(), result.answers.end(),
                                    [](const SceneObjectAnswer& a) { return !a.found; });
    if (missed || result.false_detections > 0) {
      evaluation.scenes_with_errors.push_back(scene);
    }
    for (SceneObjectAnswer& answer : result.answers)
      evaluation.answers.push_back(std::move(answer));
  }
  return evaluation;
}

}  // namespace

SceneEvaluation evaluateScenes(const vision::Perception& perception,
                               const SceneEvaluationOptions& options,
                               const EvaluationProgress& progress) {
  std::vector<SceneResult> results(options.scenes);
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  detail::parallelFor(options.scenes, options.threads, [&](std::size_t i) {
    results[i] = evaluateScene(perception, options, i);
    const std::size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(finished, options.scenes);
    }
  });
  return collect(results, static_cast<std::size_t>(options.table.max_objects));
}

Result<std::vector<LabeledScene>> labeledScenes(const std::vector<io::LabelRow>& rows) {
  std::vector<LabeledScene> scenes;
  std::map<std::string, std::size_t> index_of;
  for (const io::LabelRow& row : rows) {
    if (row.mask.empty()) {
      return Error{ErrorCode::InvalidInput,
                   row.file +
                       ": an object without a mask (column 'mask'): a table's objects "
                       "are told apart by their masks"};
    }
    auto placement = row.placement.empty() ? Result<render::Placement>(render::Placement::Apart)
                                           : fromString<render::Placement>(row.placement);
    if (!placement) {
      return Error{ErrorCode::InvalidInput, row.file + ": " + placement.error().message};
    }
    const auto [where, added] = index_of.emplace(row.file, scenes.size());
    if (added) scenes.push_back({row.file, {}});
    scenes[where->second].objects.push_back({row.color, row.shape, row.mask, *placement});
  }
  return scenes;
}

Result<SceneEvaluation> evaluateLabeledScenes(const vision::Perception& perception,
                                              const std::vector<LabeledScene>& scenes,
                                              double min_iou,
                                              std::size_t threads,
                                              const EvaluationProgress& progress) {
  std::vector<SceneResult> results(scenes.size());
  std::vector<std::optional<Error>> unreadable(scenes.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  detail::parallelFor(scenes.size(), threads, [&](std::size_t i) {
    const LabeledScene& scene = scenes[i];
    auto image = vision::loadColorImage(scene.file);
    if (!image) {
      unreadable[i] = image.error();
      return;
    }
    std::vector<cv::Mat> masks;
    SceneResult& result = results[i];
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const LabeledObject& object = scene.objects[k];
      cv::Mat mask = cv::imread(object.mask, cv::IMREAD_GRAYSCALE);
      if (mask.empty() || mask.size() != image->size()) {
        unreadable[i] =
            Error{mask.empty() ? ErrorCode::IoError : ErrorCode::InvalidInput,
                  object.mask + (mask.empty() ? ": cannot read the mask"
                                              : ": the mask is not the size of " + scene.file)};
        return;
      }
      masks.push_back(std::move(mask));
      SceneObjectAnswer answer;
      answer.scene = i;
      answer.object = k;
      answer.objects_in_scene = scene.objects.size();
      answer.placement = object.placement;
      answer.color = object.color;
      answer.shape = object.shape;
      result.answers.push_back(std::move(answer));
    }
    matchObjects(perception, *image, masks, min_iou, scene.file, result);
    const std::size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(finished, scenes.size());
    }
  });
  for (const auto& error : unreadable) {
    if (error) return *error;
  }
  std::size_t largest = 0;
  for (const LabeledScene& scene : scenes) largest = std::max(largest, scene.objects.size());
  return collect(results, largest);
}

}  // namespace hybridcat::eval::perception
