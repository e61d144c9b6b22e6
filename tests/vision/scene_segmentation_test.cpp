#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "hybridcat/render/dataset.h"
#include "hybridcat/render/table_scene.h"
#include "hybridcat/vision/perception.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::vision {
namespace {

// A grey table with a gentle light gradient, 320x240.
cv::Mat table() {
  cv::Mat image(240, 320, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const auto v = cv::saturate_cast<uchar>(150 + 20.0 * x / image.cols);
      image.at<cv::Vec3b>(y, x) = {v, v, v};
    }
  }
  return image;
}

// A ball lit from the top left: brightest there, darker towards its lower right rim.
void ball(cv::Mat& image, cv::Point center, int radius, cv::Vec3d bgr) {
  for (int y = center.y - radius; y <= center.y + radius; ++y) {
    for (int x = center.x - radius; x <= center.x + radius; ++x) {
      const double dx = static_cast<double>(x - center.x) / radius;
      const double dy = static_cast<double>(y - center.y) / radius;
      if (dx * dx + dy * dy > 1.0) continue;
      const double shade = 0.75 - 0.35 * (dx + dy) / 2.0;
      auto& pixel = image.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) pixel[c] = cv::saturate_cast<uchar>(bgr[c] * shade);
    }
  }
}

SegmentationOptions options(SegmentationMode mode = SegmentationMode::Fast) {
  SegmentationOptions o;
  o.mode = mode;
  o.working_size = 320;
  return o;
}

TEST(SegmentObjects, ObjectsApartAreFoundLeftToRight) {
  cv::Mat image = table();
  ball(image, {250, 120}, 30, {40, 40, 200});                                      // red
  cv::rectangle(image, {20, 60}, {80, 110}, cv::Scalar(40, 160, 60), cv::FILLED);  // green
  ball(image, {150, 180}, 25, {40, 190, 210});                                     // yellow
  for (SegmentationMode mode : {SegmentationMode::Fast, SegmentationMode::Accurate}) {
    auto found = segmentObjects(image, options(mode));
    ASSERT_TRUE(found.ok()) << found.error().message;
    ASSERT_EQ(found->size(), 3u);
    EXPECT_NEAR((*found)[0].box.x + (*found)[0].box.width / 2.0, 50, 4);
    EXPECT_NEAR((*found)[1].box.x + (*found)[1].box.width / 2.0, 150, 4);
    EXPECT_NEAR((*found)[2].box.x + (*found)[2].box.width / 2.0, 250, 4);
    for (const Segmentation& object : *found) {
      EXPECT_GT(object.solidity, kSeveralObjectsSolidity);
      EXPECT_FALSE(object.completed);  // nothing meets it, so its outline is its own
      EXPECT_EQ(object.image.data, (*found)[0].image.data);  // one working image for all
    }
  }
}

TEST(SegmentObjects, TwoTouchingBallsOfOneColorAreSplitAtTheirNeck) {
  cv::Mat image = table();
  ball(image, {120, 120}, 40, {40, 40, 200});
  ball(image, {198, 120}, 40, {40, 40, 200});  // 2 pixels of overlap
  auto found = segmentObjects(image, options());
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_EQ(found->size(), 2u);
  EXPECT_NEAR((*found)[0].box.width, 80, 8);
  EXPECT_NEAR((*found)[1].box.width, 80, 8);
  // With no split at all (a ratio so low no neck is narrow enough) they are one region, which
  // says it may be several objects.
  SegmentationOptions never = options();
  never.split_ratio = 0.01;
  never.color_split = 0.0;
  never.concavity_split = 0.0;
  auto merged = segmentObjects(image, never);
  ASSERT_TRUE(merged.ok());
  ASSERT_EQ(merged->size(), 1u);
  EXPECT_LT((*merged)[0].solidity, kSeveralObjectsSolidity);
}

TEST(SegmentObjects, ABlockHalfOverABallOfAnotherColorIsSplitByColor) {
  cv::Mat image = table();
  // The block lies over the ball's lower right quarter. The split by shape is switched off
  // (no neck is narrow enough), so that the colors alone take them apart.
  ball(image, {130, 110}, 50, {40, 190, 210});                                        // yellow
  cv::rectangle(image, {150, 130}, {230, 200}, cv::Scalar(40, 40, 180), cv::FILLED);  // red
  SegmentationOptions by_color = options();
  by_color.split_ratio = 0.01;
  auto found = segmentObjects(image, by_color);
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_EQ(found->size(), 2u);
  // Left to right: the ball, then the block, each with its own box.
  EXPECT_NEAR((*found)[0].box.x, 80, 6);
  EXPECT_NEAR((*found)[0].box.height, 100, 8);
  EXPECT_NEAR((*found)[1].box.x + (*found)[1].box.width, 230, 6);
  EXPECT_NEAR((*found)[1].box.y + (*found)[1].box.height, 200, 6);
  // The ball, bitten by the block, is judged by the hull of what is visible of it: its area
  // over that of its enclosing circle is a disc's again.
  ASSERT_TRUE((*found)[0].completed);
  const double hull_area = cv::contourArea((*found)[0].contour);
  cv::Point2f centre;
  float radius = 0;
  cv::minEnclosingCircle((*found)[0].contour, centre, radius);
  const auto r = static_cast<double>(radius);
  EXPECT_GT(hull_area / (CV_PI * r * r), 0.8);
  EXPECT_LT(cv::countNonZero((*found)[0].mask), hull_area);  // the mask is what is visible
  SegmentationOptions neither = by_color;
  neither.color_split = 0.0;
  neither.concavity_split = 0.0;
  auto merged = segmentObjects(image, neither);
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(merged->size(), 1u);
}

TEST(SegmentObjects, ABlockOverABallOfTheSameColorIsCutBetweenTheNotches) {
  cv::Mat image = table();
  // The same block over the same ball, both red: no neck and no second color, but the outlines
  // cross at two notches.
  ball(image, {130, 110}, 50, {40, 40, 190});
  cv::rectangle(image, {150, 130}, {230, 200}, cv::Scalar(40, 40, 180), cv::FILLED);
  SegmentationOptions by_notches = options();
  by_notches.split_ratio = 0.01;
  for (SegmentationMode mode : {SegmentationMode::Fast, SegmentationMode::Accurate}) {
    by_notches.mode = mode;
    auto found = segmentObjects(image, by_notches);
    ASSERT_TRUE(found.ok()) << found.error().message;
    ASSERT_EQ(found->size(), 2u);
    EXPECT_NEAR((*found)[0].box.x, 80, 6);
    EXPECT_NEAR((*found)[0].box.y, 60, 6);
    EXPECT_NEAR((*found)[1].box.x + (*found)[1].box.width, 230, 6);
    EXPECT_NEAR((*found)[1].box.y + (*found)[1].box.height, 200, 6);
    for (const Segmentation& object : *found) {
      EXPECT_GT(cv::countNonZero(object.mask), 3000);  // neither is a sliver of the other
    }
  }
  SegmentationOptions off = by_notches;
  off.concavity_split = 0.0;
  auto merged = segmentObjects(image, off);
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(merged->size(), 1u);
}

TEST(SegmentObjects, AnAppleWithOneDentIsNotCut) {
  cv::Mat image = table();
  // A ball with one deep bite out of its side: one notch, so no cut between two.
  ball(image, {160, 120}, 60, {40, 40, 190});
  cv::circle(image, {220, 120}, 22, cv::Scalar(160, 160, 160), cv::FILLED);
  SegmentationOptions o = options();
  o.split_ratio = 0.01;
  auto found = segmentObjects(image, o);
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->size(), 1u);
}

TEST(SegmentObjects, AShadedBallWithAHighlightIsOneObject) {
  cv::Mat image = table();
  ball(image, {160, 120}, 60, {30, 130, 40});
  cv::circle(image, {140, 100}, 12, cv::Scalar(235, 240, 235), cv::FILLED);  // highlight
  for (SegmentationMode mode : {SegmentationMode::Fast, SegmentationMode::Accurate}) {
    auto found = segmentObjects(image, options(mode));
    ASSERT_TRUE(found.ok()) << found.error().message;
    EXPECT_EQ(found->size(), 1u);
  }
}

TEST(SegmentObjects, AnEmptyTableIsNoObjectNamingTheImage) {
  auto found = segmentObjects(table(), options(), "table.png");
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error().code, ErrorCode::NoObject);
  EXPECT_NE(found.error().message.find("table.png"), std::string::npos);
}

TEST(SegmentObjects, SplitOptionsAreChecked) {
  SegmentationOptions o;
  o.split_ratio = 1.0;
  EXPECT_TRUE(o.validate().has_value());
  o.split_ratio = 0.9;
  o.color_split = -0.1;
  EXPECT_TRUE(o.validate().has_value());
  o.color_split = 1.0;
  EXPECT_TRUE(o.validate().has_value());
  o.color_split = 0.25;
  o.concavity_split = 1.0;
  EXPECT_TRUE(o.validate().has_value());
  o.concavity_split = 0.1;
  o.object_grabcut_iterations = 0;
  EXPECT_TRUE(o.validate().has_value());
  o.object_grabcut_iterations = 1;
  EXPECT_FALSE(o.validate().has_value());
}

TEST(PerceiveAll, EveryObjectOfARenderedTableGetsItsColor) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok()) << perception.error().message;
  // Three objects apart, one of each of three colors, on one rendered table.
  render::TableSceneOptions options;
  options.min_objects = 3;
  options.max_objects = 3;
  options.touching_rate = 0;
  options.occluding_rate = 0;
  render::TableSceneSpec spec = render::tableDatasetScene(render::kHeldOutSeed, 2, options);
  ASSERT_EQ(spec.objects.size(), 3u);
  const render::ColorClass colors[] = {render::ColorClass::Red, render::ColorClass::Green,
                                       render::ColorClass::Yellow};
  Rng rng(4);
  for (std::size_t k = 0; k < 3; ++k) {
    spec.objects[k].color = colors[k];
    spec.objects[k].surface_bgr = render::sampleSurfaceColor(colors[k], rng);
  }
  const render::RenderedObjects rendered = render::renderTableScene(spec);
  auto percepts = perception->perceiveAll(rendered.image, "table");
  ASSERT_TRUE(percepts.ok()) << percepts.error().message;
  ASSERT_EQ(percepts->size(), 3u);
  const auto& labels = perception->channels()[0].classifier.labels();
  for (const Percept& percept : *percepts) {
    // Which true object it is: the one whose visible mask it overlaps most.
    cv::Mat found;
    cv::resize(percept.segmentation.mask, found, rendered.image.size(), 0, 0, cv::INTER_NEAREST);
    std::size_t best = 0;
    int most = -1;
    for (std::size_t k = 0; k < 3; ++k) {
      const int overlap = cv::countNonZero(found & rendered.masks[k]);
      if (overlap > most) {
        most = overlap;
        best = k;
      }
    }
    const auto& p = percept.percentages[0];
    const auto answer =
        static_cast<std::size_t>(std::distance(p.begin(), std::max_element(p.begin(), p.end())));
    EXPECT_EQ(labels[answer], render::toString(colors[best]));
  }
}

}  // namespace
}  // namespace hybridcat::vision
