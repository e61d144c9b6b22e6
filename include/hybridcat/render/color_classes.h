#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string_view>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/rng.h"

namespace hybridcat::render {

/// The paper's four object colors, plus Other for objects the classifier does not know.
enum class ColorClass { Red, Green, Yellow, Brown, Other };
inline constexpr int kKnownColorCount = 4;

/// "red", "green", "yellow", "brown", "other".
std::string_view toString(ColorClass color);
/// The names of its values (core/enum_names.h): fromString<ColorClass>(name) parses one.
const EnumNames<ColorClass, 5>& enumNames(ColorClass);

/// Where the renderer takes the meaning of the four colors from.
enum class Palette {
  /// Hand-drawn HSV ranges (colorRanges()), kept apart by gaps in hue. The default.
  Ranges,
  /// The xkcd color survey: a color is red if people call the survey color nearest to it
  /// "... red" (see color_names.h). Independent of this project's own judgement.
  Survey,
};
/// "ranges", "survey".
std::string_view toString(Palette palette);
/// The names of its values (core/enum_names.h): fromString<Palette>(name) parses one.
const EnumNames<Palette, 2>& enumNames(Palette);

/// What a color class means under Palette::Ranges, as ranges of the object's surface color in HSV
/// before lighting: hue in degrees (a range may wrap through 0), saturation and value in [0, 1].
/// Each class is a union of a typical range and its hard cases; the ranges of different classes are
/// apart by at least 7 degrees of hue, so every rendered object has one true color.
struct HsvRange {
  double hue_from;
  double hue_to;  ///< may be below hue_from: the range wraps through 0 (red)
  double sat_from;
  double sat_to;
  double val_from;
  double val_to;
  std::string_view name;  ///< e.g. "typical", "orange-red", "dull red", "pale green"
  double weight;          ///< relative frequency among the class's ranges
};

/// The ranges of one class (typical first, then hard cases).
std::span<const HsvRange> colorRanges(ColorClass color);

/// A surface color drawn from the class's ranges: which range by weight, then uniformly
/// inside it. Returns BGR in [0, 1] and names the range in `range_name` when given.
cv::Vec3f sampleSurfaceColor(ColorClass color, Rng& rng, std::string_view* range_name = nullptr);

/// A surface color of `color` under `palette`: sampleSurveyColor() (color_names.h) for the four
/// classes under Palette::Survey, else sampleSurfaceColor(). Other always comes from its ranges
/// (blue, purple, grey, orange, pink), apart from the four classes under either palette.
cv::Vec3f sampleSurfaceColor(ColorClass color,
                             Palette palette,
                             Rng& rng,
                             std::string_view* name = nullptr);

/// HSV (hue in degrees, s and v in [0, 1]) to BGR in [0, 1].
cv::Vec3f hsvToBgr(double hue, double sat, double val);

}  // namespace hybridcat::render
