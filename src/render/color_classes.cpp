#include "hybridcat/render/color_classes.h"

#include <array>
#include <cmath>
#include <string>

#include "hybridcat/render/color_names.h"

namespace hybridcat::render {
namespace {

// Neighbouring classes are kept apart by a gap in hue of at least 7 degrees (red ends at 13,
// brown starts at 20, brown ends at 36, yellow starts at 43 and ends at 58, green starts at 70)
// and brown is darker than the others, so every rendered object has one true color even after
// the light's cast has moved its hue by a few degrees.
constexpr std::array kRed{
    HsvRange{350, 8, 0.60, 1.00, 0.45, 1.00, "typical", 6},
    HsvRange{8, 13, 0.70, 1.00, 0.60, 1.00, "orange-red", 2},
    HsvRange{352, 8, 0.50, 0.80, 0.30, 0.45, "dull red", 2},
};
constexpr std::array kGreen{
    HsvRange{80, 150, 0.45, 1.00, 0.35, 1.00, "typical", 6},
    HsvRange{75, 130, 0.22, 0.45, 0.70, 1.00, "pale green", 2},
    HsvRange{70, 85, 0.55, 1.00, 0.40, 0.90, "yellow-green", 1},
};
constexpr std::array kYellow{
    HsvRange{47, 58, 0.55, 1.00, 0.72, 1.00, "typical", 7},
    HsvRange{43, 50, 0.70, 1.00, 0.66, 0.85, "golden", 2},
};
constexpr std::array kBrown{
    HsvRange{20, 36, 0.45, 0.85, 0.25, 0.52, "typical", 6},
    HsvRange{20, 34, 0.40, 0.80, 0.14, 0.25, "dark brown", 2},
    HsvRange{20, 28, 0.55, 0.85, 0.25, 0.40, "red-brown", 2},
};
// Colors of none of the four: far ones (blue, purple, grey) and ones between two classes that
// people name apart (orange: brown's hue, lighter than any brown; pink: between purple and
// red), kept 7 degrees of hue or a gap in value from every class like the classes themselves.
constexpr std::array kOther{
    HsvRange{190, 270, 0.40, 1.00, 0.35, 1.00, "blue", 3},
    HsvRange{270, 330, 0.35, 1.00, 0.35, 1.00, "purple", 2},
    HsvRange{0, 360, 0.00, 0.08, 0.15, 0.95, "grey", 1},
    HsvRange{20, 36, 0.60, 1.00, 0.70, 1.00, "orange", 2},
    HsvRange{330, 343, 0.35, 1.00, 0.50, 1.00, "pink", 1},
};

double uniform(Rng& rng, double from, double to) { return from + (to - from) * rng.uniform01(); }

}  // namespace

namespace {
constexpr EnumNames<ColorClass, 5> kColorClassNames{"color",
                                                    {{{ColorClass::Red, "red"},
                                                      {ColorClass::Green, "green"},
                                                      {ColorClass::Yellow, "yellow"},
                                                      {ColorClass::Brown, "brown"},
                                                      {ColorClass::Other, "other"}}}};
}  // namespace

const EnumNames<ColorClass, 5>& enumNames(ColorClass) { return kColorClassNames; }
std::string_view toString(ColorClass color) { return kColorClassNames.name(color); }

namespace {
constexpr EnumNames<Palette, 2> kPaletteNames{
    "palette", {{{Palette::Ranges, "ranges"}, {Palette::Survey, "survey"}}}};
}  // namespace

const EnumNames<Palette, 2>& enumNames(Palette) { return kPaletteNames; }
std::string_view toString(Palette palette) { return kPaletteNames.name(palette); }

std::span<const HsvRange> colorRanges(ColorClass color) {
  switch (color) {
    case ColorClass::Red:
      return kRed;
    case ColorClass::Green:
      return kGreen;
    case ColorClass::Yellow:
      return kYellow;
    case ColorClass::Brown:
      return kBrown;
    case ColorClass::Other:
      return kOther;
  }
  return kOther;
}

cv::Vec3f hsvToBgr(double hue, double sat, double val) {
  hue = std::fmod(std::fmod(hue, 360.0) + 360.0, 360.0);
  const double c = val * sat;
  const double h = hue / 60.0;
  const double x = c * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const double m = val - c;
  return {static_cast<float>(b + m), static_cast<float>(g + m), static_cast<float>(r + m)};
}

cv::Vec3f sampleSurfaceColor(ColorClass color, Rng& rng, std::string_view* range_name) {
  const auto ranges = colorRanges(color);
  double total = 0;
  for (const HsvRange& range : ranges) total += range.weight;
  double pick = rng.uniform01() * total;
  const HsvRange* chosen = &ranges.back();
  for (const HsvRange& range : ranges) {
    if (pick < range.weight) {
      chosen = &range;
      break;
    }
    pick -= range.weight;
  }
  double hue_to = chosen->hue_to;
  if (hue_to < chosen->hue_from) hue_to += 360.0;  // wraps through 0
  const double hue = uniform(rng, chosen->hue_from, hue_to);
  const double sat = uniform(rng, chosen->sat_from, chosen->sat_to);
  const double val = uniform(rng, chosen->val_from, chosen->val_to);
  if (range_name != nullptr) *range_name = chosen->name;
  return hsvToBgr(hue, sat, val);
}

cv::Vec3f sampleSurfaceColor(ColorClass color, Palette palette, Rng& rng, std::string_view* name) {
  if (palette == Palette::Survey && color != ColorClass::Other) {
    return sampleSurveyColor(color, rng, name);
  }
  return sampleSurfaceColor(color, rng, name);
}

}  // namespace hybridcat::render
