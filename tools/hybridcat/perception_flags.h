#pragma once

#include <cstddef>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/render/color_classes.h"
#include "hybridcat/vision/perception.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hybridcat::session {
class Session;
}  // namespace hybridcat::session

namespace hybridcat::cli {

/// Options every command that perceives images shares.
struct PerceptionFlags {
  std::string mode = "accurate";
  std::string models;  ///< directory with color_mlp.yml and shape_mlp.yml; empty: shipped
  bool parallel = false;
  double unknown_above = vision::PerceptionOptions{}.unknown_above;
  bool unknown_as_value = false;
  vision::SegmentationOptions tuning;  ///< threshold and darkening weight from the flags

  /// The perception these flags describe, or an error naming the bad flag or model file.
  Result<vision::Perception> resolve() const;
  /// The perception options alone (without the models), or an error naming the bad flag.
  Result<vision::PerceptionOptions> options() const;
};

/// The features a new store of images takes: `task`'s, or with --unknown-as-value or --models
/// those of the perception (the task's colors, the colors a person named, `unknown`), which
/// the images will give.
Result<Schema> newStoreSchema(const PerceptionFlags& flags, Schema task);

/// An existing store whose features the --models widen (a color a person named since it was
/// made) is carried over to them (Session::widenSchema()), with a line on stderr unless
/// `quiet`. Any other difference is left for the first image to report.
Status widenStoreToModels(const PerceptionFlags& flags, session::Session& session, bool quiet);

/// --mode, --models, --parallel, --unknown-above, --unknown-as-value and the segmentation tuning;
/// `when` starts each help text (e.g. "images variant: ").
void addPerceptionFlags(CLI::App& command, PerceptionFlags& flags, const std::string& when = "");

/// --threshold and --darkening-weight, the segmentation's two tuning knobs.
void addSegmentationTuning(CLI::App& command,
                           vision::SegmentationOptions& options,
                           const std::string& when = "");

/// --palette: what the renderer's four colors mean (survey or ranges).
void addPaletteOption(CLI::App& command, std::string& palette);
Result<render::Palette> resolvePalette(const std::string& palette);

/// --color-inputs: which L*a*b* channels the color network is trained on (ab or abl); `when`
/// starts the help text (e.g. "with --cross-validate: ").
void addColorInputsOption(CLI::App& command,
                          std::string& color_inputs,
                          const std::string& when = "");
Result<vision::ColorInputs> resolveColorInputs(const std::string& color_inputs);

/// --photo-weight: how many times a training photograph counts against one render; `when`
/// starts the help text. Returns the option, for further constraints.
CLI::Option* addPhotoWeightOption(CLI::App& command,
                                  std::size_t& weight,
                                  const std::string& when = "");

}  // namespace hybridcat::cli
