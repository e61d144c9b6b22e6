// hybridcat train: renders the training scenes and trains the paper's two MLPs, optionally on
// labeled photographs too. With the default options it rewrites the shipped models in models/
// bit for bit.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/perception/training.h"
#include "model_adaptation.h"
#include "perception_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

struct TrainOptions {
  std::string output = "models";
  std::string photos;
  eval::perception::PerceptionTrainingOptions training;
  std::string palette{render::toString(render::SceneOptions{}.palette)};
  std::string color_inputs{vision::toString(vision::ColorInputs::AB)};
  bool adapt = false;
  std::string base;  ///< models to adapt; empty: the shipped ones
  bool known_colors_only = false;
  bool quiet = false;
};

// --adapt: the base models with the photographs added as site examples (P13), in seconds.
int runAdaptation(const TrainOptions& o) {
  eval::perception::PerceptionTrainingOptions training = o.training;
  training.name_new_colors = !o.known_colors_only;
  auto adapted = adaptModelsInto(o.base, training, o.output);
  if (!adapted) return reportError(adapted.error());
  std::cout << "adapted " << (o.base.empty() ? std::string("the shipped models") : o.base) << " to "
            << adapted->photos << " photographs of " << o.photos << " (" << adapted->examples
            << " color examples) in " << o.output << "\n";
  for (const std::string& color : adapted->new_colors) {
    std::cout << "new color: " << color
              << " (answered for objects nearest its examples; a store widens to it)\n";
  }
  for (const Error& left_out : adapted->photos_left_out) {
    std::cerr << "hybridcat: warning: " << left_out.message << "\n";
  }
  return kExitOk;
}

int runTrainCommand(TrainOptions o) {
  auto palette = resolvePalette(o.palette);
  if (!palette) return reportError(palette.error());
  o.training.scene.palette = *palette;
  auto color_inputs = resolveColorInputs(o.color_inputs);
  if (!color_inputs) return reportError(color_inputs.error());
  o.training.color_inputs = *color_inputs;
  if (!o.photos.empty()) {
    auto rows = io::readLabelsCsv(o.photos);
    if (!rows) return reportError(rows.error());
    if (rows->empty()) {
      return reportError({ErrorCode::InvalidInput, o.photos + ": the labels file has no rows"});
    }
    o.training.photos = std::move(*rows);
    // The file's name only: where the set lies must not change the model files.
    o.training.photos_source = std::filesystem::path(o.photos).filename().string();
  }
  if (o.adapt) {
    if (o.training.photos.empty()) {
      return reportError({ErrorCode::InvalidArgument, "--adapt needs --photos"});
    }
    return runAdaptation(o);
  }
  if (!o.base.empty()) {
    return reportError({ErrorCode::InvalidArgument, "--from names the models --adapt adapts"});
  }
  if (o.known_colors_only) {
    return reportError({ErrorCode::InvalidArgument, "--known-colors-only is for --adapt"});
  }
  if (auto error = createOutputDirectory(o.output)) return reportError(*error);
  Progress progress("render and extract", !o.quiet);
  auto trained = eval::perception::trainPerceptionModels(o.training, std::ref(progress));
  if (!trained) return reportError(trained.error());
  const std::filesystem::path directory(o.output);
  if (auto saved = trained->color.save((directory / vision::kColorModelFile).string()); !saved) {
    return reportError(saved.error());
  }
  if (auto saved = trained->shape.save((directory / vision::kShapeModelFile).string()); !saved) {
    return reportError(saved.error());
  }
  TextTable table({"model", "hidden nodes", "samples", "training accuracy", "file"});
  table.addRow({"color", std::to_string(trained->color.hiddenNodes()),
                std::to_string(trained->samples), formatNumber(trained->color_training_accuracy, 4),
                (directory / vision::kColorModelFile).string()});
  table.addRow({"shape", std::to_string(trained->shape.hiddenNodes()),
                std::to_string(trained->samples), formatNumber(trained->shape_training_accuracy, 4),
                (directory / vision::kShapeModelFile).string()});
  table.print(std::cout);
  if (trained->skipped > 0) {
    std::cout << trained->skipped << " segmentations found no object and were left out\n";
  }
  if (!o.training.photos.empty()) {
    std::cout << "photographs of " << o.photos << ": " << trained->color_photos
              << " trained the color network and " << trained->shape_photos
              << " the shape network, each weighted " << o.training.photo_weight << "\n";
  }
  for (const Error& left_out : trained->photos_left_out) {
    std::cerr << "hybridcat: warning: " << left_out.message << "\n";
  }
  return kExitOk;
}

}  // namespace

void addTrainCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<TrainOptions>();
  auto* command = app.add_subcommand(
      "train",
      "Render labeled scenes and train the color (8-10-4) and shape (2-2-2) MLPs with RPROP, "
      "on labeled photographs too with --photos; the defaults reproduce the shipped models in "
      "models/ bit for bit");
  command->add_option("--out,-o", o->output, "directory for color_mlp.yml and shape_mlp.yml")
      ->capture_default_str();
  command->add_option("--seed", o->training.seed, "seed of the training scenes")
      ->check(within64Bits())
      ->capture_default_str();
  command
      ->add_option("--unknown-quantile", o->training.novelty.quantile,
                   "share of each color's training objects that its unknown-color threshold "
                   "keeps inside (docs/perception.md, P12)")
      ->check(CLI::Range(0.5, 1.0))
      ->capture_default_str();
  command->add_option("--scenes", o->training.scenes, "training scenes to render")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{16}, std::size_t{1000000}));
  command
      ->add_option("--iterations", o->training.color.max_iterations,
                   "RPROP epochs at most, for both networks")
      ->capture_default_str()
      ->each([o](const std::string&) {
        o->training.shape.max_iterations = o->training.color.max_iterations;
      });
  command
      ->add_option("--threads", o->training.threads,
                   "threads for rendering and features (0: all cores); results do not "
                   "depend on it")
      ->capture_default_str();
  command->add_option("--photos", o->photos,
                      "labels file of photographs to train on next to the renders (header "
                      "file,color,shape as for perception-eval; a color or shape outside the "
                      "classes trains only the other network)");
  command->add_flag("--adapt", o->adapt,
                    "adapt models to the --photos in seconds instead of training: each "
                    "photograph's color becomes an example of its label that objects near it "
                    "are answered by (docs/perception.md, P13); a color the models do not know "
                    "becomes a class of its own (P15)");
  command->add_flag("--known-colors-only", o->known_colors_only,
                    "with --adapt: skip photographs of colors the models do not know instead "
                    "of adding them as classes");
  command->add_option("--from", o->base, "with --adapt: the models to adapt (default: shipped)");
  command
      ->add_option("--site-scale", o->training.novelty.site_scale,
                   "with --adapt: the fraction of its distance a photograph's example counts")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  addPhotoWeightOption(*command, o->training.photo_weight);
  addSegmentationTuning(*command, o->training.segmentation);
  addPaletteOption(*command, o->palette);
  addColorInputsOption(*command, o->color_inputs);
  command->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runTrainCommand(*o); }; });
}

}  // namespace hybridcat::cli
