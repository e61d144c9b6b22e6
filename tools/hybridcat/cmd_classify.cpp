// hybridcat classify: perceives images (files or camera frames) and prints each object's color
// and shape percentages with the feature vectors they came from.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/io/provenance_json.h"
#include "hybridcat/session/object_source.h"
#include "hybridcat/vision/debug_figures.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/percept_json.h"
#include "percept_output.h"
#include "perception_flags.h"

namespace hybridcat::cli {
namespace {

struct ClassifyOptions {
  std::vector<std::string> images;
  PerceptionFlags perception;
  bool json = false;
  std::string debug;
  int camera = -1;
  bool all_objects = false;
};

// Every object of one picture (--all-objects): a block per object, left to right, and with
// --debug the picture with the objects numbered in that order.
void classifyAll(const ClassifyOptions& o,
                 const vision::Perception& perception,
                 const std::string& name,
                 const cv::Mat& image,
                 nlohmann::json& results,
                 int& exit_code) {
  auto percepts = perception.perceiveAll(image, name);
  if (!percepts) {
    exit_code = reportError(percepts.error());
    results.push_back({{"file", name}, {"error", percepts.error().message}});
    return;
  }
  std::string figure;
  if (!o.debug.empty()) {
    std::vector<vision::Segmentation> objects;
    std::vector<std::string> captions;
    for (const vision::Percept& percept : *percepts) {
      objects.push_back(percept.segmentation);
      captions.push_back(perceptCaption(perception, percept));
    }
    std::error_code ec;
    std::filesystem::create_directories(o.debug, ec);
    figure = (std::filesystem::path(o.debug) /
              (std::filesystem::path(name).stem().string() + "_objects.png"))
                 .string();
    if (ec || !cv::imwrite(figure, vision::drawSceneFigure(image, objects, captions))) {
      exit_code = reportError({ErrorCode::IoError, figure + ": cannot write"});
      figure.clear();
    }
  }
  for (std::size_t k = 0; k < percepts->size(); ++k) {
    const std::string label =
        name + " object " + std::to_string(k + 1) + " of " + std::to_string(percepts->size());
    if (!o.json) printPercept(std::cout, label, (*percepts)[k], perception.schema());
    nlohmann::json entry = vision::perceptToJson((*percepts)[k], perception.schema());
    entry["file"] = name;
    entry["object"] = k + 1;
    entry["objects"] = percepts->size();
    if (!figure.empty()) entry["debug"] = {figure};
    results.push_back(std::move(entry));
  }
  if (!o.json && !figure.empty()) std::cout << "objects numbered in " << figure << "\n";
}

int runClassifyCommand(const ClassifyOptions& o) {
  auto perception = o.perception.resolve();
  if (!perception) return reportError(perception.error());
  if (o.images.empty() && o.camera < 0) {
    return reportError({ErrorCode::InvalidArgument, "name at least one image, or --camera N"});
  }
  nlohmann::json results = nlohmann::json::array();
  int exit_code = kExitOk;
  auto classify = [&](const std::string& name, const Result<cv::Mat>& image) {
    if (o.all_objects && image) {
      classifyAll(o, *perception, name, *image, results, exit_code);
      return;
    }
    Result<vision::Percept> percept =
        image ? perception->perceive(*image, name) : Result<vision::Percept>(image.error());
    if (!percept) {
      exit_code = reportError(percept.error());
      results.push_back({{"file", name}, {"error", percept.error().message}});
      return;
    }
    if (!o.json) printPercept(std::cout, name, *percept, perception->schema());
    nlohmann::json entry = vision::perceptToJson(*percept, perception->schema());
    entry["file"] = name;
    if (!o.debug.empty()) {
      const std::string stem = std::filesystem::path(name).stem().string();
      auto written = vision::writeDebugFigures(
          o.debug, stem, vision::drawDebugFigures(*image, percept->segmentation));
      if (!written) {
        exit_code = reportError(written.error());
      } else {
        entry["debug"] = *written;
      }
    }
    results.push_back(std::move(entry));
  };
  for (const std::string& file : o.images) classify(file, vision::loadColorImage(file));
  if (o.camera >= 0) {
    auto camera = session::CameraSource::open(o.camera);
    if (!camera) return reportError(camera.error());
    std::cerr << "camera " << o.camera
              << ": press Enter to classify a frame, q and Enter to stop\n";
    std::string line;
    int frame = 0;
    while (std::getline(std::cin, line) && line != "q") {
      // A camera always gives an item: a frame, or why there is none.
      auto taken = camera->next();
      classify("camera" + std::to_string(o.camera) + "_frame" + std::to_string(++frame),
               (*taken)->image);
    }
  }
  if (o.json) {
    const nlohmann::json document = {
        {"provenance",
         io::provenanceToJson(makeProvenance(
             "hybridcat-classify", 1,
             o.perception.mode + " segmentation" +
                 (o.perception.models.empty() ? "" : ", models of " + o.perception.models)))},
        {"images", std::move(results)}};
    std::cout << document.dump(2) << "\n";
  }
  return exit_code;
}

}  // namespace

void addClassifyCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<ClassifyOptions>();
  auto* command = app.add_subcommand(
      "classify",
      "Perceive the object in each image (or with --all-objects every object): color and shape "
      "percentages and the feature vectors behind them");
  command->add_option("images", o->images, "image files (PNG, JPEG, ...)");
  addPerceptionFlags(*command, o->perception);
  command->add_flag("--json", o->json,
                    "print a JSON array, one entry per image (file, color, shape, inputs, or "
                    "error)");
  command->add_option("--debug", o->debug,
                      "write the paper's figures per image into this directory: silhouette, "
                      "quartered bounding box, rotated rectangle and enclosing circle");
  command->add_flag("--all-objects", o->all_objects,
                    "every object in each image, left to right, not only the largest; --debug "
                    "then draws them numbered (NAME_objects.png)");
  command->add_option("--camera", o->camera,
                      "also classify frames of camera N (OpenCV index), one per Enter key");
  command->callback([o, &runner] { runner = [o] { return runClassifyCommand(*o); }; });
}

}  // namespace hybridcat::cli
