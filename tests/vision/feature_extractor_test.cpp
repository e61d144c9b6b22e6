#include "hybridcat/vision/feature_extractor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace hybridcat::vision {
namespace {

// A segmentation of exactly `mask` (what segmentObject would return for a perfect answer).
Segmentation segmentationOf(const cv::Mat& image, const cv::Mat& mask) {
  Segmentation s;
  s.image = image;
  s.mask = mask;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  s.contour = contours.at(0);
  s.box = cv::boundingRect(s.contour);
  return s;
}

cv::Vec3b labOf(const cv::Scalar& bgr) {
  cv::Mat pixel(1, 1, CV_8UC3, bgr);
  cv::Mat lab;
  cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  return lab.at<cv::Vec3b>(0, 0);
}

TEST(ShapeRatioExtractor, FilledCircleGivesQuarterPiAndOne) {
  cv::Mat mask = cv::Mat::zeros(400, 400, CV_8U);
  cv::circle(mask, {200, 200}, 150, cv::Scalar(255), cv::FILLED);
  const cv::Mat image(mask.size(), CV_8UC3, cv::Scalar(0, 0, 200));
  auto ratios = ShapeRatioExtractor().extract(segmentationOf(image, mask));
  ASSERT_TRUE(ratios.ok());
  EXPECT_NEAR((*ratios)[0], std::numbers::pi / 4, 0.01);
  EXPECT_NEAR((*ratios)[1], 1.0, 0.02);
}

TEST(ShapeRatioExtractor, AxisAlignedRectangleGivesOneAndAreaOverCircle) {
  cv::Mat mask = cv::Mat::zeros(400, 400, CV_8U);
  cv::rectangle(mask, cv::Rect(100, 150, 200, 100), cv::Scalar(255), cv::FILLED);
  const cv::Mat image(mask.size(), CV_8UC3, cv::Scalar(0, 200, 0));
  auto ratios = ShapeRatioExtractor().extract(segmentationOf(image, mask));
  ASSERT_TRUE(ratios.ok());
  EXPECT_NEAR((*ratios)[0], 1.0, 1e-6);
  // The contour runs through pixel centres: a 199 x 99 polygon in a circle of its half diagonal.
  const double expected = 199.0 * 99.0 / (std::numbers::pi * (199.0 * 199.0 + 99.0 * 99.0) / 4);
  EXPECT_NEAR((*ratios)[1], expected, 0.005);
}

TEST(ShapeRatioExtractor, SquareGivesTwoOverPi) {
  cv::Mat mask = cv::Mat::zeros(300, 300, CV_8U);
  cv::rectangle(mask, cv::Rect(50, 50, 201, 201), cv::Scalar(255), cv::FILLED);
  const cv::Mat image(mask.size(), CV_8UC3, cv::Scalar(0, 200, 200));
  auto ratios = ShapeRatioExtractor().extract(segmentationOf(image, mask));
  ASSERT_TRUE(ratios.ok());
  EXPECT_NEAR((*ratios)[0], 1.0, 1e-6);
  EXPECT_NEAR((*ratios)[1], 2.0 / std::numbers::pi, 0.002);
}

TEST(ColorQuarterExtractor, TwoColoredDiscAveragesEachHalf) {
  // Left half red, right half green, on black; the box split falls on the colour boundary.
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
  cv::circle(mask, {100, 100}, 80, cv::Scalar(255), cv::FILLED);
  const cv::Scalar red(30, 30, 220);
  const cv::Scalar green(40, 180, 40);
  image(cv::Rect(0, 0, 100, 200)).setTo(red);
  image(cv::Rect(100, 0, 100, 200)).setTo(green);
  auto inputs = ColorQuarterExtractor().extract(segmentationOf(image, mask));
  ASSERT_TRUE(inputs.ok());
  ASSERT_EQ(inputs->size(), 8u);
  const cv::Vec3b r = labOf(red);
  const cv::Vec3b g = labOf(green);
  // Order: top-left, top-right, bottom-left, bottom-right; a then b.
  const float expected[8] = {float(r[1]), float(r[2]), float(g[1]), float(g[2]),
                             float(r[1]), float(r[2]), float(g[1]), float(g[2])};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR((*inputs)[i], expected[i], 0.5) << "input " << i;
  }
}

TEST(ColorQuarterExtractor, EmptyQuarterTakesTheObjectAverage) {
  // An L-shaped object: its bounding box's top-right quarter holds no object pixel.
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
  mask(cv::Rect(20, 20, 60, 160)).setTo(255);
  mask(cv::Rect(20, 120, 160, 60)).setTo(255);
  image.setTo(cv::Scalar(20, 200, 220), mask);  // yellow everywhere on the object
  auto inputs = ColorQuarterExtractor().extract(segmentationOf(image, mask));
  ASSERT_TRUE(inputs.ok());
  const cv::Vec3b y = labOf(cv::Scalar(20, 200, 220));
  EXPECT_NEAR((*inputs)[2], y[1], 0.5);
  EXPECT_NEAR((*inputs)[3], y[2], 0.5);
}

TEST(ColorQuarterExtractor, WithLightnessAppendsEachQuartersL) {
  // Top half light yellow, bottom half dark brown: a/b first, as in the paper, then L.
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
  mask(cv::Rect(40, 40, 120, 120)).setTo(255);
  const cv::Scalar light(60, 210, 230);
  const cv::Scalar dark(20, 50, 90);
  image(cv::Rect(0, 0, 200, 100)).setTo(light);
  image(cv::Rect(0, 100, 200, 100)).setTo(dark);
  const Segmentation segmentation = segmentationOf(image, mask);
  auto paper = ColorQuarterExtractor().extract(segmentation);
  auto with_l = ColorQuarterExtractor(ColorInputs::ABL).extract(segmentation);
  ASSERT_TRUE(paper.ok() && with_l.ok());
  ASSERT_EQ(with_l->size(), 12u);
  EXPECT_EQ(ColorQuarterExtractor(ColorInputs::ABL).inputCount(), 12);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ((*with_l)[i], (*paper)[i]) << "input " << i;
  const cv::Vec3b l = labOf(light);
  const cv::Vec3b d = labOf(dark);
  const float expected_l[4] = {float(l[0]), float(l[0]), float(d[0]), float(d[0])};
  for (std::size_t q = 0; q < 4; ++q) EXPECT_NEAR((*with_l)[8 + q], expected_l[q], 0.5);
}

TEST(ColorInputs, NamesAndCountsRoundTrip) {
  for (ColorInputs inputs : {ColorInputs::AB, ColorInputs::ABL}) {
    EXPECT_EQ(fromString<ColorInputs>(toString(inputs)).value(), inputs);
    EXPECT_EQ(colorInputsWithCount(colorInputCount(inputs)), inputs);
  }
  EXPECT_FALSE(fromString<ColorInputs>("lab").ok());
  EXPECT_FALSE(colorInputsWithCount(9).has_value());
}

}  // namespace
}  // namespace hybridcat::vision
