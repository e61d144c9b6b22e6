#include "hybridcat/vision/segmentation.h"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/imgproc.hpp>

#include "hybridcat/eval/perception/evaluation.h"

namespace hybridcat::vision {
namespace {

// A table with a light gradient and vignetting, and a soft shadow, as a camera sees it.
cv::Mat table(cv::Size size, cv::Scalar color) {
  cv::Mat image(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double dx = (x - size.width / 2.0) / size.width;
      const double dy = (y - size.height / 2.0) / size.height;
      const double light = (0.85 + 0.25 * dx) * (1.0 - 0.6 * (dx * dx + dy * dy));
      for (int c = 0; c < 3; ++c) {
        image.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(color[c] * light);
      }
    }
  }
  return image;
}

// Darkens `image` by 40 percent inside a disc: a cast shadow with a sharp rim.
void castShadow(cv::Mat& image, cv::Point center, int radius) {
  cv::Mat shadow = cv::Mat::zeros(image.size(), CV_8U);
  cv::circle(shadow, center, radius, cv::Scalar(255), cv::FILLED);
  cv::Mat darker;
  image.convertTo(darker, -1, 0.6);
  darker.copyTo(image, shadow);
}

SegmentationOptions mode(SegmentationMode m) {
  SegmentationOptions options;
  options.mode = m;
  return options;
}

class SegmentationModes : public ::testing::TestWithParam<SegmentationMode> {};

TEST_P(SegmentationModes, FindsADiscOnAShadedTable) {
  cv::Mat image = table({640, 480}, cv::Scalar(170, 190, 200));
  cv::Mat truth = cv::Mat::zeros(image.size(), CV_8U);
  cv::circle(truth, {300, 260}, 90, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  castShadow(image, {330, 280}, 90);  // beside the disc
  image.setTo(cv::Scalar(30, 40, 190), truth);
  // The shadow's sharp edge must not pass for texture either.
  for (const double texture : {0.0, 3.0}) {
    SegmentationOptions options = mode(GetParam());
    options.shadow_texture = texture;
    auto found = segmentObject(image, options);
    ASSERT_TRUE(found.ok()) << found.error().message;
    cv::Mat expected;
    cv::resize(truth, expected, found->mask.size(), 0, 0, cv::INTER_AREA);
    EXPECT_GT(eval::perception::maskIou(found->mask, expected > 127), 0.93)
        << "shadow_texture " << texture;
    EXPECT_EQ(found->competing, 0);
  }
}

TEST_P(SegmentationModes, FindsAPaleBlockOnWhitePaper) {
  cv::Mat image = table({640, 480}, cv::Scalar(235, 240, 245));
  cv::Mat truth = cv::Mat::zeros(image.size(), CV_8U);
  const cv::RotatedRect block({320, 240}, {180, 120}, 30);
  cv::Point2f corners[4];
  block.points(corners);
  std::vector<cv::Point> polygon(corners, corners + 4);
  cv::fillConvexPoly(truth, polygon, cv::Scalar(255));
  image.setTo(cv::Scalar(170, 225, 180), truth);  // pale green
  auto found = segmentObject(image, mode(GetParam()));
  ASSERT_TRUE(found.ok()) << found.error().message;
  cv::Mat expected;
  cv::resize(truth, expected, found->mask.size(), 0, 0, cv::INTER_AREA);
  EXPECT_GT(eval::perception::maskIou(found->mask, expected > 127), 0.93);
}

// Grey fur on light paper: every pixel is the paper darkened by one factor in all channels,
// as in a shadow, but the factor changes from patch to patch. Beside it lies a smooth shadow.
TEST_P(SegmentationModes, ShadowTextureKeepsATexturedNeutralObject) {
  cv::Mat image = table({640, 480}, cv::Scalar(226, 232, 236));
  const cv::Mat paper = image.clone();
  cv::Mat truth = cv::Mat::zeros(image.size(), CV_8U);
  cv::circle(truth, {300, 240}, 100, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  castShadow(image, {340, 270}, 100);
  cv::RNG rng(11);
  for (int y = 0; y < image.rows; y += 4) {
    for (int x = 0; x < image.cols; x += 4) {
      const double factor = rng.uniform(0.45, 0.8);
      for (int dy = 0; dy < 4; ++dy) {
        for (int dx = 0; dx < 4; ++dx) {
          if (truth.at<uchar>(y + dy, x + dx) == 0) continue;
          const cv::Vec3b p = paper.at<cv::Vec3b>(y + dy, x + dx);
          for (int c = 0; c < 3; ++c) {
            image.at<cv::Vec3b>(y + dy, x + dx)[c] = cv::saturate_cast<uchar>(p[c] * factor);
          }
        }
      }
    }
  }
  SegmentationOptions options = mode(GetParam());
  options.shadow_texture = 3;
  auto found = segmentObject(image, options);
  ASSERT_TRUE(found.ok()) << found.error().message;
  cv::Mat expected;
  cv::resize(truth, expected, found->mask.size(), 0, 0, cv::INTER_AREA);
  EXPECT_GT(eval::perception::maskIou(found->mask, expected > 127), 0.9);
  EXPECT_EQ(found->competing, 0);

  // Without the texture rule the fur passes for shadow.
  options.shadow_texture = 0;
  auto untextured = segmentObject(image, options);
  if (untextured.ok()) {
    EXPECT_LT(eval::perception::maskIou(untextured->mask, expected > 127), 0.5);
  } else {
    EXPECT_EQ(untextured.error().code, ErrorCode::NoObject);
  }
}

TEST_P(SegmentationModes, EmptyTableIsNoObject) {
  const cv::Mat image = table({640, 480}, cv::Scalar(120, 140, 150));
  auto found = segmentObject(image, mode(GetParam()), "empty.png");
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error().code, ErrorCode::NoObject);
  EXPECT_NE(found.error().message.find("empty.png"), std::string::npos);
}

TEST_P(SegmentationModes, PureNoiseIsNoObject) {
  cv::Mat image(480, 640, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  auto found = segmentObject(image, mode(GetParam()));
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error().code, ErrorCode::NoObject);
}

// Texture on the object or the table breaks an object's mask into pieces along thin lines
// that match the table (a dark groove of a walnut on dark wood). A gap of 2.5% of the image
// side is the same physical gap in both working sizes, and both must bridge it.
TEST_P(SegmentationModes, JoinsAnObjectSplitByAThinLineOfTableColor) {
  const cv::Mat bare = table({640, 480}, cv::Scalar(170, 190, 200));
  cv::Mat image = bare.clone();
  cv::Mat truth = cv::Mat::zeros(image.size(), CV_8U);
  cv::circle(truth, {320, 240}, 110, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  table({640, 480}, cv::Scalar(30, 40, 190)).copyTo(image, truth);
  cv::Mat groove = cv::Mat::zeros(image.size(), CV_8U);
  cv::line(groove, {320, 100}, {320, 380}, cv::Scalar(255), 16);  // 8 pixels at 320, 4 at 160
  bare.copyTo(image, groove);
  auto found = segmentObject(image, mode(GetParam()));
  ASSERT_TRUE(found.ok()) << found.error().message;
  cv::Mat expected;
  cv::resize(truth, expected, found->mask.size(), 0, 0, cv::INTER_AREA);
  EXPECT_GT(eval::perception::maskIou(found->mask, expected > 127), 0.93);
  // A closing of 5 pixels at 320 leaves the groove open: half the disc is the object.
  SegmentationOptions narrow = mode(GetParam());
  narrow.working_size = 320;
  narrow.closing = 5;
  auto split = segmentObject(image, narrow);
  ASSERT_TRUE(split.ok()) << split.error().message;
  cv::resize(truth, expected, split->mask.size(), 0, 0, cv::INTER_AREA);
  EXPECT_LT(eval::perception::maskIou(split->mask, expected > 127), 0.6);
}

TEST_P(SegmentationModes, ReportsCompetingObjects) {
  cv::Mat image = table({640, 480}, cv::Scalar(200, 200, 200));
  cv::circle(image, {180, 240}, 70, cv::Scalar(30, 30, 200), cv::FILLED);
  cv::circle(image, {460, 240}, 60, cv::Scalar(30, 200, 30), cv::FILLED);
  auto found = segmentObject(image, mode(GetParam()));
  ASSERT_TRUE(found.ok());
  EXPECT_EQ(found->competing, 1);
  // The larger one wins.
  EXPECT_LT(found->box.x + found->box.width / 2, found->image.cols / 2);
}

INSTANTIATE_TEST_SUITE_P(BothModes,
                         SegmentationModes,
                         ::testing::Values(SegmentationMode::Accurate, SegmentationMode::Fast),
                         [](const auto& param_info) {
                           return std::string(toString(param_info.param));
                         });

TEST(SegmentationOptions, RejectsOutOfRangeValues) {
  SegmentationOptions options;
  options.threshold = -1;
  EXPECT_TRUE(options.validate().has_value());
  options = {};
  options.working_size = 8;
  EXPECT_TRUE(options.validate().has_value());
  options = {};
  options.shadow_tolerance = 1.5;
  EXPECT_TRUE(options.validate().has_value());
  options = {};
  options.shadow_texture = -1;
  EXPECT_TRUE(options.validate().has_value());
  options.shadow_texture = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(options.validate().has_value());
  options = {};
  options.closing = -1;
  EXPECT_TRUE(options.validate().has_value());
  EXPECT_FALSE(SegmentationOptions{}.validate().has_value());
}

}  // namespace
}  // namespace hybridcat::vision
