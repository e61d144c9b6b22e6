#pragma once

#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/render/color_classes.h"
#include "hybridcat/vision/perception.h"

namespace CLI {
class App;
}

namespace hybridcat::cli {

/// Options every command that perceives images shares.
struct PerceptionFlags {
  std::string mode = "accurate";
  std::string models;  ///< directory with color_mlp.yml and shape_mlp.yml; empty: shipped
  bool parallel = false;
  vision::SegmentationOptions tuning;  ///< threshold and darkening weight from the flags

  /// The perception these flags describe, or an error naming the bad flag or model file.
  Result<vision::Perception> resolve() const;
};

void addPerceptionFlags(CLI::App& command, PerceptionFlags& flags);

/// --threshold and --darkening-weight, the segmentation's two tuning knobs.
void addSegmentationTuning(CLI::App& command, vision::SegmentationOptions& options);

/// --palette: what the renderer's four colors mean (survey or ranges).
void addPaletteOption(CLI::App& command, std::string& palette);
Result<render::Palette> resolvePalette(const std::string& palette);

/// The model files `hybridcat train` writes into a directory.
inline constexpr const char* kColorModelFile = "color_mlp.yml";
inline constexpr const char* kShapeModelFile = "shape_mlp.yml";

}  // namespace hybridcat::cli
