#include "hybridcat/render/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hybridcat/render/dataset.h"

namespace hybridcat::render {
namespace {

TEST(RenderScene, SameSeedSamePixels) {
  const SceneOptions options;
  const RenderedScene a = renderScene(datasetScene(3, 17, options));
  const RenderedScene b = renderScene(datasetScene(3, 17, options));
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.mask, b.mask, cv::NORM_INF), 0.0);
  const RenderedScene c = renderScene(datasetScene(3, 18, options));
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0.0);
}

TEST(RenderScene, ObjectLiesInsideTheImageAtTheDrawnSize) {
  SceneOptions options;
  options.width = 320;
  options.height = 240;
  for (std::size_t i = 0; i < 32; ++i) {
    const SceneSpec spec = datasetScene(5, i, options);
    const RenderedScene scene = renderScene(spec);
    ASSERT_EQ(scene.image.size(), cv::Size(320, 240));
    ASSERT_EQ(scene.image.type(), CV_8UC3);
    const cv::Rect box = cv::boundingRect(scene.mask);
    EXPECT_GT(box.x, 0);
    EXPECT_GT(box.y, 0);
    EXPECT_LT(box.x + box.width, 320);
    EXPECT_LT(box.y + box.height, 240);
    const bool round = spec.kind == ObjectKind::Apple || spec.kind == ObjectKind::Ball;
    const double reach = spec.radius * (round ? 1.05 : std::hypot(1.0, spec.aspect));
    EXPECT_LE(std::max(box.width, box.height), 2 * reach + 2);
    EXPECT_GE(std::max(box.width, box.height), 1.6 * spec.radius);
  }
}

TEST(DatasetScene, CyclesThroughEveryKindAndColor) {
  const SceneOptions options;
  for (std::size_t i = 0; i < 20; ++i) {
    const SceneSpec spec = datasetScene(1, i, options, true);
    EXPECT_EQ(spec.kind, static_cast<ObjectKind>(i % 4));
    EXPECT_EQ(spec.color, static_cast<ColorClass>((i / 4) % 5));
  }
}

// Smallest hue distance in degrees between two ranges on the hue circle (0 when they overlap).
double hueGap(const HsvRange& a, const HsvRange& b) {
  const double a_to = a.hue_to < a.hue_from ? a.hue_to + 360 : a.hue_to;
  const double b_to = b.hue_to < b.hue_from ? b.hue_to + 360 : b.hue_to;
  double gap = 360;
  for (double shift : {-360.0, 0.0, 360.0}) {
    const double from = b.hue_from + shift;
    const double to = b_to + shift;
    if (from <= a_to && a.hue_from <= to) return 0;
    gap = std::min(gap, std::min(std::fabs(from - a_to), std::fabs(a.hue_from - to)));
  }
  return gap;
}

TEST(ColorClasses, KnownClassesAreApartInHueWhereTheirValuesOverlap) {
  const ColorClass known[] = {ColorClass::Red, ColorClass::Green, ColorClass::Yellow,
                              ColorClass::Brown};
  for (ColorClass a : known) {
    for (ColorClass b : known) {
      if (a == b) continue;
      for (const HsvRange& ra : colorRanges(a)) {
        for (const HsvRange& rb : colorRanges(b)) {
          const bool value_overlap = ra.val_from < rb.val_to && rb.val_from < ra.val_to;
          if (!value_overlap) continue;
          EXPECT_GE(hueGap(ra, rb), 7.0)
              << toString(a) << " " << ra.name << " vs " << toString(b) << " " << rb.name;
        }
      }
    }
  }
}

TEST(ColorClasses, UnknownColorsAreApartFromEveryClassWhereTheyOverlap) {
  for (ColorClass known :
       {ColorClass::Red, ColorClass::Green, ColorClass::Yellow, ColorClass::Brown}) {
    for (const HsvRange& other : colorRanges(ColorClass::Other)) {
      for (const HsvRange& range : colorRanges(known)) {
        const bool overlap = other.val_from < range.val_to && range.val_from < other.val_to &&
                             other.sat_from < range.sat_to && range.sat_from < other.sat_to;
        if (!overlap) continue;
        EXPECT_GE(hueGap(other, range), 7.0)
            << "other " << other.name << " vs " << toString(known) << " " << range.name;
      }
    }
  }
}

TEST(ColorClasses, ParseAndPrintRoundTrip) {
  for (ColorClass c : {ColorClass::Red, ColorClass::Green, ColorClass::Yellow, ColorClass::Brown,
                       ColorClass::Other}) {
    EXPECT_EQ(fromString<ColorClass>(toString(c)).value(), c);
  }
  EXPECT_FALSE(fromString<ColorClass>("blue").ok());
}

}  // namespace
}  // namespace hybridcat::render
