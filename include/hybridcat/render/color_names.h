#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string_view>

#include "hybridcat/core/rng.h"
#include "hybridcat/render/color_classes.h"

namespace hybridcat::render {

/// A color as people name it: one entry of the xkcd color survey (2010; public domain), as
/// matplotlib ships it: 949 names, each with the sRGB color the survey's participants gave it.
/// Only the renderer's survey palette uses it, as an independent definition of the four
/// color classes.
struct NamedColor {
  std::string_view name;  ///< e.g. "brick red", "pale green", "light brown"
  std::uint32_t rgb;      ///< 0xRRGGBB, sRGB

  /// The color as the renderer uses it: BGR in [0, 1].
  cv::Vec3f bgr() const {
    return {static_cast<float>(rgb & 0xFFu) / 255.0f,
            static_cast<float>((rgb >> 8) & 0xFFu) / 255.0f,
            static_cast<float>((rgb >> 16) & 0xFFu) / 255.0f};
  }
};

/// All survey colors, in the survey's order.
std::span<const NamedColor> surveyColors();

/// The class a color name belongs to: its last word when that is red, green, yellow or brown
/// ("yellowish green" is green, "greenish yellow" yellow), Other for every other name
/// ("orange", "tan", "olive", "maroon").
ColorClass classOfColorName(std::string_view name);

/// The survey color nearest to `bgr` (BGR in [0, 1], sRGB) by Euclidean distance in CIE
/// L*a*b* (Delta E 1976).
const NamedColor& nearestSurveyColor(const cv::Vec3f& bgr);

/// How far the survey palette moves a surface color away from the survey color it starts
/// from, in Delta E (uniformly inside a ball of this radius in L*a*b*).
inline constexpr double kSurveyJitter = 12.0;

/// A surface color of `color` (Red to Brown) as the survey defines it: a survey color of the
/// class, moved by up to kSurveyJitter in L*a*b*, kept only where its nearest survey color is
/// still of the class (so every color has one true class and none is named otherwise, e.g.
/// orange). Returns BGR in [0, 1] and names the survey color it started from.
cv::Vec3f sampleSurveyColor(ColorClass color, Rng& rng, std::string_view* name = nullptr);

}  // namespace hybridcat::render
