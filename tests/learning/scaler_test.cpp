#include "hybridcat/learning/scaler.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace hybridcat::learning {
namespace {

TEST(StandardScaler, CentresAndScalesEveryColumnAndPassesConstantsThrough) {
  cv::Mat samples = (cv::Mat_<float>(4, 2) << 1, 5, 3, 5, 5, 5, 7, 5);
  const StandardScaler scaler = StandardScaler::fit(samples);
  ASSERT_EQ(scaler.inputCount(), 2);
  EXPECT_FLOAT_EQ(scaler.mean.at<float>(0, 0), 4.0f);
  EXPECT_FLOAT_EQ(scaler.mean.at<float>(0, 1), 5.0f);
  EXPECT_FLOAT_EQ(scaler.scale.at<float>(0, 1), 1.0f);  // constant column
  const cv::Mat scaled = scaler.transform(samples);
  double sum = 0, squares = 0;
  for (int r = 0; r < 4; ++r) {
    const double v = static_cast<double>(scaled.at<float>(r, 0));
    sum += v;
    squares += v * v;
    EXPECT_FLOAT_EQ(scaled.at<float>(r, 1), 0.0f);
  }
  EXPECT_NEAR(sum / 4, 0.0, 1e-6);
  EXPECT_NEAR(squares / 4, 1.0, 1e-5);
}

TEST(StandardScaler, WritesAndReadsBackAndRefusesABadScale) {
  cv::Mat samples = (cv::Mat_<float>(3, 1) << 0, 1, 2);
  const StandardScaler scaler = StandardScaler::fit(samples);
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  scaler.write(out, "scaler");
  const std::string text = out.releaseAndGetString();
  cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  const auto back = StandardScaler::read(in["scaler"]);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(cv::norm(back->mean, scaler.mean), 0.0);
  EXPECT_EQ(cv::norm(back->scale, scaler.scale), 0.0);

  StandardScaler broken = scaler;
  broken.scale = cv::Mat::zeros(1, 1, CV_32F);
  cv::FileStorage bad(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  broken.write(bad, "scaler");
  const std::string bad_text = bad.releaseAndGetString();
  cv::FileStorage bad_in(bad_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  EXPECT_FALSE(StandardScaler::read(bad_in["scaler"]).ok());
}

}  // namespace
}  // namespace hybridcat::learning
