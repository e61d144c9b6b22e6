#include "perception_flags.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "hybridcat/session/session.h"

namespace hybridcat::cli {

Result<vision::PerceptionOptions> PerceptionFlags::options() const {
  vision::PerceptionOptions options;
  options.segmentation = tuning;
  auto segmentation_mode = fromString<vision::SegmentationMode>(mode);
  if (!segmentation_mode) {
    return Error{ErrorCode::InvalidArgument, "--mode: " + segmentation_mode.error().message};
  }
  options.segmentation.mode = *segmentation_mode;
  options.parallel = parallel;
  options.unknown_above = unknown_above;
  options.unknown_as_value = unknown_as_value;
  if (auto error = options.validate()) {
    return Error{error->code, "--unknown-above: " + error->message};
  }
  return options;
}

Result<vision::Perception> PerceptionFlags::resolve() const {
  auto resolved = options();
  if (!resolved) return resolved.error();
  const vision::PerceptionOptions& options = *resolved;
  if (models.empty()) return vision::Perception::withShippedModels(options);
  return vision::Perception::fromModelDirectory(models, options);
}

Result<Schema> newStoreSchema(const PerceptionFlags& flags, Schema task) {
  if (!flags.unknown_as_value && flags.models.empty()) return task;
  auto perception = flags.resolve();
  if (!perception) return perception.error();
  return perception->schema();
}

Status widenStoreToModels(const PerceptionFlags& flags, session::Session& session, bool quiet) {
  if (flags.models.empty()) return Ok{};
  auto perception = flags.resolve();
  if (!perception) return perception.error();
  const Schema before = session.schema();
  const Schema& wider = perception->schema();
  if (wider == before || !before.positionsIn(wider)) return Ok{};
  if (auto widened = session.widenSchema(wider); !widened) return widened;
  if (!quiet) {
    std::cerr << session.store().path() << ": widened from " << before.describe() << " to "
              << wider.describe() << " (the new colors 0 in every category and episode)\n";
  }
  return Ok{};
}

void addPerceptionFlags(CLI::App& command, PerceptionFlags& flags, const std::string& when) {
  command
      .add_option("--mode", flags.mode,
                  when +
                      "segmentation: accurate (background model + GrabCut) or fast "
                      "(background model only, smaller working image)")
      ->capture_default_str();
  command.add_option("--models", flags.models,
                     when +
                         "directory with color_mlp.yml and shape_mlp.yml (default: the "
                         "shipped models)");
  command.add_flag("--parallel", flags.parallel,
                   when + "run the color and shape extractors on two threads per image");
  command
      .add_option("--unknown-above", flags.unknown_above,
                  when +
                      "call an object's color unknown when its novelty (distance to the color "
                      "model's training data over its class's threshold) is above this; inf: "
                      "never")
      ->capture_default_str();
  command.add_flag("--unknown-as-value", flags.unknown_as_value,
                   when +
                       "give the learner an unknown color as a value of its own: the color "
                       "feature gains the characteristic 'unknown' (a new store takes it)");
  addSegmentationTuning(command, flags.tuning, when);
}

void addSegmentationTuning(CLI::App& command,
                           vision::SegmentationOptions& options,
                           const std::string& when) {
  command
      .add_option("--threshold", options.threshold,
                  when +
                      "segmentation: distance from the background model, in robust standard "
                      "deviations of the image border, above which a pixel is object-like")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
      .add_option("--darkening-weight", options.darkening_weight,
                  when +
                      "segmentation: weight of darkening in the distance (low ignores "
                      "shadows)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command
      .add_option("--shadow-texture", options.shadow_texture,
                  when +
                      "segmentation: a would-be shadow rougher in lightness than this many "
                      "times the image border is object, not shadow (0: off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--closing", options.closing,
                  when +
                      "segmentation: diameter in pixels of the closing that joins an object's "
                      "pieces (0: 1/32 of the working size, 5 in fast mode and 11 in accurate)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--working-size", options.working_size,
                  when +
                      "segmentation: longer side in pixels the image is reduced to first (0: 320 "
                      "in accurate mode, 160 in fast)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--grabcut-iterations", options.grabcut_iterations,
                  when + "segmentation: GrabCut iterations in accurate mode")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  command
      .add_option("--object-grabcut-iterations", options.object_grabcut_iterations,
                  when + "several objects: GrabCut iterations per object in accurate mode")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  command
      .add_option("--split-ratio", options.split_ratio,
                  when +
                      "several objects: a region is split where the narrowing between two of "
                      "its parts is below this fraction of the smaller part's half width")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.99));
  command
      .add_option("--color-split", options.color_split,
                  when +
                      "several objects: a region of two colors is split between them when "
                      "their histogram dips below this fraction of its lower peak (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  command
      .add_option("--concavity-split", options.concavity_split,
                  when +
                      "several objects: a region that neither narrows nor changes color is cut "
                      "between two notches of its outline deeper than this fraction of its "
                      "radius (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
}

void addPaletteOption(CLI::App& command, std::string& palette) {
  command
      .add_option("--palette", palette,
                  "what the rendered colors mean: ranges (hand-drawn HSV ranges) or survey (the "
                  "colors people name red, green, yellow, brown in the xkcd color survey)")
      ->capture_default_str();
}

Result<render::Palette> resolvePalette(const std::string& palette) {
  auto parsed = fromString<render::Palette>(palette);
  if (!parsed) return Error{parsed.error().code, "--palette: " + parsed.error().message};
  return *parsed;
}

void addColorInputsOption(CLI::App& command, std::string& color_inputs, const std::string& when) {
  command
      .add_option("--color-inputs", color_inputs,
                  when +
                      "inputs of the color network: ab (the paper's a/b quarter averages) or "
                      "abl (those and the quarters' lightness L)")
      ->capture_default_str();
}

Result<vision::ColorInputs> resolveColorInputs(const std::string& color_inputs) {
  auto parsed = fromString<vision::ColorInputs>(color_inputs);
  if (!parsed) return Error{parsed.error().code, "--color-inputs: " + parsed.error().message};
  return *parsed;
}

CLI::Option* addPhotoWeightOption(CLI::App& command, std::size_t& weight, const std::string& when) {
  return command
      .add_option("--photo-weight", weight,
                  when + "how many times each photograph counts against one render")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
}

}  // namespace hybridcat::cli
