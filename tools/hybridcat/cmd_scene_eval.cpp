// hybridcat scene-eval: multi-object perception on held-out table scenes: detection precision
// and recall by mask overlap, and each found object's color and shape.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/core/format.h"
#include "hybridcat/eval/perception/scene_evaluation.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/io/provenance_json.h"
#include "hybridcat/vision/debug_figures.h"
#include "hybridcat/vision/image_input.h"
#include "percept_output.h"
#include "perception_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

namespace ep = eval::perception;

struct SceneEvalOptions {
  ep::SceneEvaluationOptions evaluation;
  std::string palette{render::toString(render::SceneOptions{}.palette)};
  PerceptionFlags perception;
  std::string labels;  ///< a labels file of pictures of tables, instead of renders
  std::string figures;
  std::size_t figures_limit = 12;
  bool json = false;
  bool quiet = false;
};

void addTallyRow(TextTable& table, const std::string& name, const ep::DetectionTally& tally) {
  table.addRow({name, std::to_string(tally.objects), shareCell(tally.found, tally.objects),
                std::to_string(tally.merged), std::to_string(tally.partial),
                std::to_string(tally.missed), shareCell(tally.color_right, tally.found),
                shareCell(tally.shape_right, tally.found),
                shareCell(tally.color_unknown, tally.found)});
}

nlohmann::json tallyJson(const ep::DetectionTally& tally) {
  return {{"objects", tally.objects},
          {"found", tally.found},
          {"merged", tally.merged},
          {"partial", tally.partial},
          {"missed", tally.missed},
          {"recall", tally.recall()},
          {"color_accuracy", tally.colorAccuracy()},
          {"shape_accuracy", tally.shapeAccuracy()},
          {"color_unknown", tally.color_unknown}};
}

nlohmann::json evaluationJson(const ep::SceneEvaluation& result, const SceneEvalOptions& o) {
  nlohmann::json out;
  out["mode"] = o.perception.mode;
  if (o.labels.empty()) {
    out["seed"] = o.evaluation.seed;
    out["min_objects"] = o.evaluation.table.min_objects;
    out["max_objects"] = o.evaluation.table.max_objects;
  } else {
    out["labels"] = o.labels;
  }
  out["scenes"] = result.scenes;
  out["min_iou"] = o.evaluation.min_iou;
  out["detections"] = result.detections;
  out["false_detections"] = result.false_detections;
  out["precision"] = result.precision();
  out["several_suspected"] = result.several_suspected;
  out["all"] = tallyJson(result.tally());
  for (render::Placement placement :
       {render::Placement::Apart, render::Placement::Touching, render::Placement::Occluding}) {
    out["by_placement"][std::string(render::toString(placement))] =
        tallyJson(result.tally(placement));
  }
  nlohmann::json sizes = nlohmann::json::array();
  for (std::size_t n = 1; n < result.detections_by_size.size(); ++n) {
    if (result.tallyOfSize(n).objects == 0) continue;
    nlohmann::json size = tallyJson(result.tallyOfSize(n));
    size["objects_in_scene"] = n;
    size["precision"] = result.precisionOfSize(n);
    sizes.push_back(std::move(size));
  }
  out["by_size"] = std::move(sizes);
  nlohmann::json failures = nlohmann::json::array();
  for (const Error& failure : result.failures) failures.push_back(failure.message);
  out["failures"] = std::move(failures);
  nlohmann::json answers = nlohmann::json::array();
  for (const ep::SceneObjectAnswer& a : result.answers) {
    answers.push_back({{"scene", a.scene},
                       {"object", a.object},
                       {"objects_in_scene", a.objects_in_scene},
                       {"placement", render::toString(a.placement)},
                       {"color", a.color},
                       {"shape", a.shape},
                       {"visible", a.visible},
                       {"found", a.found},
                       {"miss", ep::toString(a.miss)},
                       {"iou", a.iou},
                       {"answer_color", a.answer_color},
                       {"answer_shape", a.answer_shape},
                       {"color_unknown", a.color_unknown}});
  }
  out["answers"] = std::move(answers);
  return out;
}

// The scenes with errors drawn: found objects numbered with their answers, and the outline of
// every true object that none matched in red.
// A scene's picture and its objects' true masks: rendered again, or read from the labels.
using SceneSource = std::function<Result<render::RenderedObjects>(std::size_t scene)>;

Result<std::size_t> writeErrorFigures(const vision::Perception& perception,
                                      const ep::SceneEvaluation& result,
                                      const SceneEvalOptions& o,
                                      const SceneSource& source) {
  std::error_code ec;
  std::filesystem::create_directories(o.figures, ec);
  if (ec) return Error{ErrorCode::IoError, o.figures + ": cannot create: " + ec.message()};
  std::size_t written = 0;
  for (std::size_t scene : result.scenes_with_errors) {
    if (written == o.figures_limit) break;
    auto read = source(scene);
    if (!read) return read.error();
    const render::RenderedObjects& rendered = *read;
    cv::Mat figure = rendered.image.clone();
    auto percepts = perception.perceiveAll(rendered.image);
    if (percepts) {
      std::vector<vision::Segmentation> objects;
      std::vector<std::string> captions;
      for (const vision::Percept& percept : *percepts) {
        objects.push_back(percept.segmentation);
        captions.push_back(perceptCaption(perception, percept));
      }
      figure = vision::drawSceneFigure(rendered.image, objects, captions);
    }
    for (const ep::SceneObjectAnswer& answer : result.answers) {
      if (answer.scene != scene || answer.found) continue;
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(rendered.masks[answer.object].clone(), contours, cv::RETR_EXTERNAL,
                       cv::CHAIN_APPROX_SIMPLE);
      cv::polylines(figure, contours, true, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    }
    const std::string path =
        (std::filesystem::path(o.figures) / ("scene_" + std::to_string(scene) + ".png")).string();
    if (!cv::imwrite(path, figure)) return Error{ErrorCode::IoError, path + ": cannot write"};
    ++written;
  }
  return written;
}

int runSceneEvalCommand(SceneEvalOptions& o) {
  auto palette = resolvePalette(o.palette);
  if (!palette) return reportError(palette.error());
  o.evaluation.table.scene.palette = *palette;
  if (auto error = o.evaluation.table.validate()) return reportError(*error);
  std::vector<ep::LabeledScene> labeled;
  if (!o.labels.empty()) {
    auto rows = io::readLabelsCsv(o.labels);
    if (!rows) return reportError(rows.error());
    auto scenes = ep::labeledScenes(*rows);
    if (!scenes) return reportError(scenes.error());
    if (scenes->empty()) {
      return reportError({ErrorCode::InvalidInput, o.labels + ": the labels file has no rows"});
    }
    labeled = std::move(*scenes);
  }
  auto perception = o.perception.resolve();
  if (!perception) return reportError(perception.error());
  Progress progress("scene-eval", !o.quiet);
  const auto report = [&](std::size_t done, std::size_t total) { progress(done, total); };
  ep::SceneEvaluation result;
  if (labeled.empty()) {
    result = ep::evaluateScenes(*perception, o.evaluation, report);
  } else {
    auto evaluated = ep::evaluateLabeledScenes(*perception, labeled, o.evaluation.min_iou,
                                               o.evaluation.threads, report);
    if (!evaluated) return reportError(evaluated.error());
    result = std::move(*evaluated);
  }
  const SceneSource source = [&](std::size_t scene) -> Result<render::RenderedObjects> {
    if (labeled.empty()) {
      return render::renderTableScene(
          render::tableDatasetScene(o.evaluation.seed, scene, o.evaluation.table));
    }
    render::RenderedObjects read;
    auto image = vision::loadColorImage(labeled[scene].file);
    if (!image) return image.error();
    read.image = *image;
    for (const ep::LabeledObject& object : labeled[scene].objects)
      read.masks.push_back(cv::imread(object.mask, cv::IMREAD_GRAYSCALE));
    return read;
  };
  if (!o.figures.empty()) {
    auto written = writeErrorFigures(*perception, result, o, source);
    if (!written) return reportError(written.error());
    std::cerr << "scene-eval: " << *written << " figures of scenes with errors in " << o.figures
              << "\n";
  }
  if (o.json) {
    nlohmann::json out = evaluationJson(result, o);
    out["provenance"] = io::provenanceToJson(makeProvenance(
        "hybridcat-scene-eval", 1, o.perception.mode + " segmentation", o.evaluation.seed));
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  const ep::DetectionTally all = result.tally();
  std::cout << "perception (" << o.perception.mode << " segmentation) on " << result.scenes;
  if (labeled.empty()) {
    std::cout << " held-out table scenes of " << o.evaluation.table.min_objects << " to "
              << o.evaluation.table.max_objects << " objects (seed " << o.evaluation.seed << ")";
  } else {
    std::cout << " labeled pictures of " << o.labels;
  }
  std::cout << ": " << all.objects << " objects, " << result.failures.size()
            << " scenes without an answer\n"
            << "detection at mask overlap >= " << formatNumber(o.evaluation.min_iou, 2)
            << ": precision "
            << shareCell(result.detections - result.false_detections, result.detections)
            << ", recall " << shareCell(all.found, all.objects) << "\n"
            << "found objects whose outline is far from convex (possibly several): "
            << result.several_suspected << "\n\n";
  TextTable placements({"placement", "objects", "found", "merged", "partial", "missed",
                        "color right", "shape right", "color unknown"});
  addTallyRow(placements, "all", all);
  for (render::Placement placement :
       {render::Placement::Apart, render::Placement::Touching, render::Placement::Occluding}) {
    addTallyRow(placements, std::string(render::toString(placement)), result.tally(placement));
  }
  placements.print(std::cout);
  std::cout << "(not found: merged with another object, found in part or too large, or not at "
               "all; color and shape among the found objects; a placement is how an object "
               "lies against those drawn before it)\n\n";
  TextTable sizes(
      {"objects in scene", "objects", "precision", "recall", "color right", "shape right"});
  for (std::size_t n = 1; n < result.detections_by_size.size(); ++n) {
    const ep::DetectionTally tally = result.tallyOfSize(n);
    if (tally.objects == 0) continue;
    sizes.addRow({std::to_string(n), std::to_string(tally.objects),
                  formatNumber(result.precisionOfSize(n), 3), formatNumber(tally.recall(), 3),
                  formatNumber(tally.colorAccuracy(), 3), formatNumber(tally.shapeAccuracy(), 3)});
  }
  sizes.print(std::cout);
  for (const Error& failure : result.failures)
    std::cout << "no answer: " << failure.message << "\n";
  return kExitOk;
}

}  // namespace

void addSceneEvalCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<SceneEvalOptions>();
  auto* command = app.add_subcommand(
      "scene-eval",
      "Multi-object perception on held-out rendered tables of several objects (apart, touching, "
      "partly hidden): detection precision and recall by mask overlap, and each object's color "
      "and shape");
  auto& e = o->evaluation;
  auto* labels = command->add_option(
      "--labels", o->labels,
      "a labels file of pictures of tables instead of renders: a row per object (file, color, "
      "shape, mask: its visible mask, 8-bit, the picture's size; optional placement), as "
      "hybridcat render --max-objects writes");
  auto* count = command->add_option("--count,-n", e.scenes, "table scenes to evaluate")
                    ->capture_default_str()
                    ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  auto* seed = command->add_option("--seed", e.seed, "seed of the scenes")
                   ->check(within64Bits())
                   ->capture_default_str();
  labels->excludes(count)->excludes(seed);
  command->add_option("--width", e.table.scene.width, "image width in pixels")
      ->capture_default_str();
  command->add_option("--height", e.table.scene.height, "image height in pixels")
      ->capture_default_str();
  command->add_option("--min-objects", e.table.min_objects, "fewest objects on a table")
      ->capture_default_str();
  command->add_option("--max-objects", e.table.max_objects, "most objects on a table (<= 16)")
      ->capture_default_str();
  command
      ->add_option("--touching-rate", e.table.touching_rate,
                   "probability that an object is placed against another")
      ->capture_default_str();
  command
      ->add_option("--occluding-rate", e.table.occluding_rate,
                   "probability that an object is placed partly over another")
      ->capture_default_str();
  command
      ->add_option("--max-hidden", e.table.max_hidden,
                   "largest share of an object that another may hide")
      ->capture_default_str();
  command->add_flag("--other", e.table.with_other, "also draw objects of unknown colors");
  command->add_option("--min-iou", e.min_iou, "mask overlap at which a found object matches")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 1.0));
  addPaletteOption(*command, o->palette);
  addPerceptionFlags(*command, o->perception);
  command->add_option("--figures", o->figures,
                      "write a picture of each scene with a missed object or a false detection "
                      "into this directory: found objects numbered with their answers, missed "
                      "ones outlined in red");
  command->add_option("--figures-limit", o->figures_limit, "most pictures --figures writes")
      ->capture_default_str();
  command->add_option("--threads", e.threads, "threads (0: all cores)")->capture_default_str();
  command->add_flag("--json", o->json,
                    "print JSON: precision, recall and accuracies overall, per placement and per "
                    "scene size, and every true object's answer");
  command->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runSceneEvalCommand(*o); }; });
}

}  // namespace hybridcat::cli
