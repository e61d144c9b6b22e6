#include "hybridcat/render/color_names.h"

#include <gtest/gtest.h>

#include <array>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hybridcat/render/dataset.h"
#include "hybridcat/render/scene.h"

namespace hybridcat::render {
namespace {

cv::Vec3f labOf(cv::Vec3f bgr) {
  const cv::Mat pixel(1, 1, CV_32FC3, &bgr);
  cv::Mat lab;
  cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  return lab.at<cv::Vec3f>(0, 0);
}

const NamedColor& named(std::string_view name) {
  for (const NamedColor& color : surveyColors()) {
    if (color.name == name) return color;
  }
  throw std::runtime_error("not in the survey: " + std::string(name));
}

TEST(SurveyColors, HoldsTheWholeSurveyIncludingNamesWithApostrophes) {
  EXPECT_EQ(surveyColors().size(), 949u);
  EXPECT_EQ(named("red").rgb, 0xe50000u);
  EXPECT_EQ(named("brick red").rgb, 0x8f1402u);
  EXPECT_EQ(named("robin's egg").rgb, 0x6dedfdu);
  std::array<int, 5> per_class{};
  for (const NamedColor& color : surveyColors()) {
    ++per_class[static_cast<std::size_t>(classOfColorName(color.name))];
  }
  // Names ending in red, green, yellow, brown; the other 658 name other colors.
  EXPECT_EQ(per_class, (std::array<int, 5>{36, 171, 39, 45, 658}));
}

TEST(SurveyColors, ANameBelongsToTheClassOfItsLastWord) {
  EXPECT_EQ(classOfColorName("yellowish green"), ColorClass::Green);
  EXPECT_EQ(classOfColorName("greenish yellow"), ColorClass::Yellow);
  EXPECT_EQ(classOfColorName("reddish brown"), ColorClass::Brown);
  EXPECT_EQ(classOfColorName("brownish red"), ColorClass::Red);
  EXPECT_EQ(classOfColorName("red"), ColorClass::Red);
  EXPECT_EQ(classOfColorName("burnt orange"), ColorClass::Other);
  EXPECT_EQ(classOfColorName("red orange"), ColorClass::Other);
  EXPECT_EQ(classOfColorName("tan"), ColorClass::Other);
  EXPECT_EQ(classOfColorName("other"), ColorClass::Other);
}

TEST(SurveyColors, NearestToASurveyColorIsThatColor) {
  for (const NamedColor& color : surveyColors()) {
    // Two names may share one sRGB value; then either is nearest.
    ASSERT_EQ(nearestSurveyColor(color.bgr()).rgb, color.rgb) << color.name;
  }
  // Pure sRGB red lies nearest to a red, a mid grey nearest to a grey.
  EXPECT_EQ(classOfColorName(nearestSurveyColor({0, 0, 1}).name), ColorClass::Red);
  EXPECT_NE(std::string(nearestSurveyColor({0.5f, 0.5f, 0.5f}).name).find("grey"),
            std::string::npos);
}

TEST(SurveyPalette, SampledColorsStayNearTheirNameAndInTheirClass) {
  Rng rng(11);
  for (ColorClass color :
       {ColorClass::Red, ColorClass::Green, ColorClass::Yellow, ColorClass::Brown}) {
    int moved = 0;
    for (int i = 0; i < 300; ++i) {
      std::string_view start;
      const cv::Vec3f bgr = sampleSurveyColor(color, rng, &start);
      for (int ch = 0; ch < 3; ++ch) {
        ASSERT_GE(bgr[ch], 0.0f);
        ASSERT_LE(bgr[ch], 1.0f);
      }
      ASSERT_EQ(classOfColorName(start), color) << start;
      ASSERT_EQ(classOfColorName(nearestSurveyColor(bgr).name), color)
          << toString(color) << " from " << start;
      const double distance = cv::norm(labOf(bgr) - labOf(named(start).bgr()));
      ASSERT_LE(distance, kSurveyJitter + 0.5) << start;
      if (distance > 1.0) ++moved;
    }
    // The jitter really spreads the colors: nearly every draw leaves its survey color.
    EXPECT_GT(moved, 250) << toString(color);
  }
}

TEST(SurveyPalette, ScenesDrawTheirColorFromTheSurveyAndRepeatForASeed) {
  SceneOptions options;
  options.palette = Palette::Survey;
  for (std::size_t i = 0; i < 40; ++i) {
    const SceneSpec spec = datasetScene(4, i, options, true);
    if (spec.color == ColorClass::Other) {
      // Unknown colors keep their ranges (blue, purple, grey) under both palettes.
      EXPECT_TRUE(spec.color_range == "blue" || spec.color_range == "purple" ||
                  spec.color_range == "grey")
          << spec.color_range;
      continue;
    }
    EXPECT_EQ(classOfColorName(spec.color_range), spec.color) << spec.color_range;
    EXPECT_EQ(classOfColorName(nearestSurveyColor(spec.surface_bgr).name), spec.color);
    const SceneSpec again = datasetScene(4, i, options, true);
    EXPECT_EQ(again.surface_bgr, spec.surface_bgr);
  }
}

TEST(Palette, ParseAndPrintRoundTrip) {
  for (Palette palette : {Palette::Ranges, Palette::Survey}) {
    EXPECT_EQ(fromString<Palette>(toString(palette)).value(), palette);
  }
  EXPECT_FALSE(fromString<Palette>("xkcd").ok());
  EXPECT_EQ(SceneOptions{}.palette, Palette::Ranges);
}

}  // namespace
}  // namespace hybridcat::render
