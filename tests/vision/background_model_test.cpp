// The background model is private to vision; its header sits beside its source.
#include "../../src/vision/background_model.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace hybridcat::vision::detail {
namespace {

// A table lit unevenly from left to right, with an object in the middle and, optionally, a
// cast shadow (the same table darker by a third) and a dark patch of another colour.
struct Scene {
  cv::Mat lab, bgr;
};

Scene scene(bool with_shadow) {
  cv::Mat image(80, 120, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const auto level = static_cast<unsigned char>(150 + x / 2);
      image.at<cv::Vec3b>(y, x) = {level, level, static_cast<unsigned char>(level - 10)};
    }
  }
  cv::rectangle(image, {50, 30, 20, 20}, cv::Scalar(30, 40, 200), cv::FILLED);
  if (with_shadow) {
    for (int y = 30; y < 50; ++y) {
      for (int x = 75; x < 95; ++x) {
        cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c) p[c] = static_cast<unsigned char>(p[c] * 2 / 3);
      }
    }
    // As dark, but darker in red than in blue: a change of colour, so an object.
    for (int y = 55; y < 70; ++y) {
      for (int x = 75; x < 95; ++x) {
        cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
        p[0] = static_cast<unsigned char>(p[0] * 3 / 4);
        p[2] = static_cast<unsigned char>(p[2] / 2);
      }
    }
  }
  Scene s;
  image.convertTo(s.bgr, CV_32FC3);
  cv::Mat lab8;
  cv::cvtColor(image, lab8, cv::COLOR_BGR2Lab);
  lab8.convertTo(s.lab, CV_32FC3);
  return s;
}

TEST(BackgroundDistance, TheObjectIsFarAndTheUnevenTableIsNear) {
  const Scene s = scene(false);
  const cv::Mat distance = backgroundDistance(s.lab, s.bgr, DistanceWeights{});
  ASSERT_EQ(distance.size(), s.lab.size());
  const auto object = static_cast<double>(distance.at<float>(40, 60));
  const auto table_left = static_cast<double>(distance.at<float>(40, 10));
  const auto table_right = static_cast<double>(distance.at<float>(40, 110));
  EXPECT_GT(object, 10 * std::max(table_left, table_right));
}

TEST(BackgroundDistance, ACastShadowIsTableNotObject) {
  const Scene s = scene(true);
  const cv::Mat distance = backgroundDistance(s.lab, s.bgr, DistanceWeights{});
  EXPECT_EQ(distance.at<float>(40, 85), 0.0f);
  EXPECT_GT(distance.at<float>(40, 60), 1.0f);
  EXPECT_GT(distance.at<float>(62, 85), 1.0f);
}

}  // namespace
}  // namespace hybridcat::vision::detail
