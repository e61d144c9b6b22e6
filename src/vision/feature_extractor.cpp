#include "hybridcat/vision/feature_extractor.h"

#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "hybridcat/imaging/lab_tables.h"

namespace hybridcat::vision {

namespace {
constexpr EnumNames<ColorInputs, 2> kColorInputsNames{
    "color inputs", {{{ColorInputs::AB, "ab"}, {ColorInputs::ABL, "abl"}}}};
}  // namespace

const EnumNames<ColorInputs, 2>& enumNames(ColorInputs) { return kColorInputsNames; }
std::string_view toString(ColorInputs inputs) { return kColorInputsNames.name(inputs); }

int colorInputCount(ColorInputs inputs) { return inputs == ColorInputs::AB ? 8 : 12; }

std::optional<ColorInputs> colorInputsWithCount(int count) {
  for (ColorInputs inputs : {ColorInputs::AB, ColorInputs::ABL}) {
    if (colorInputCount(inputs) == count) return inputs;
  }
  return std::nullopt;
}

Result<std::vector<float>> ColorQuarterExtractor::extract(const Segmentation& segmentation) const {
  const cv::Rect box = segmentation.box;
  if (box.area() == 0 || segmentation.mask.empty()) {
    return Error{ErrorCode::NoObject, "color: the segmentation holds no object"};
  }
  // Only the box is converted: the rest of the image never enters the features.
  imaging::ensureLabTables();
  cv::Mat lab;
  cv::cvtColor(segmentation.image(box), lab, cv::COLOR_BGR2Lab);
  const cv::Mat mask = segmentation.mask(box);
  const int mid_x = box.width / 2;
  const int mid_y = box.height / 2;
  // Sums of a and b and pixel counts per quarter (0 top-left, 1 top-right, 2 bottom-left,
  // 3 bottom-right). An odd middle row or column goes to the lower or right quarter.
  std::array<double, 4> sum_l{};
  std::array<double, 4> sum_a{};
  std::array<double, 4> sum_b{};
  std::array<double, 4> count{};
  for (int y = 0; y < box.height; ++y) {
    const auto* pixel = lab.ptr<cv::Vec3b>(y);
    const auto* inside = mask.ptr<uchar>(y);
    const std::size_t row_half = y < mid_y ? 0 : 2;
    for (int x = 0; x < box.width; ++x) {
      if (inside[x] == 0) continue;
      const std::size_t q = row_half + (x < mid_x ? 0 : 1);
      sum_l[q] += pixel[x][0];
      sum_a[q] += pixel[x][1];
      sum_b[q] += pixel[x][2];
      count[q] += 1.0;
    }
  }
  const double total = count[0] + count[1] + count[2] + count[3];
  if (total == 0.0) return Error{ErrorCode::NoObject, "color: the object has no pixels"};
  const double all_a = (sum_a[0] + sum_a[1] + sum_a[2] + sum_a[3]) / total;
  const double all_b = (sum_b[0] + sum_b[1] + sum_b[2] + sum_b[3]) / total;
  std::vector<float> inputs;
  inputs.reserve(static_cast<std::size_t>(inputCount()));
  for (std::size_t q = 0; q < 4; ++q) {
    const bool empty = count[q] == 0.0;
    inputs.push_back(static_cast<float>(empty ? all_a : sum_a[q] / count[q]));
    inputs.push_back(static_cast<float>(empty ? all_b : sum_b[q] / count[q]));
  }
  if (inputs_ == ColorInputs::ABL) {
    const double all_l = (sum_l[0] + sum_l[1] + sum_l[2] + sum_l[3]) / total;
    for (std::size_t q = 0; q < 4; ++q) {
      inputs.push_back(static_cast<float>(count[q] == 0.0 ? all_l : sum_l[q] / count[q]));
    }
  }
  return inputs;
}

cv::Mat colorNoveltyProjection() {
  constexpr float kQuarter = 0.25f;
  constexpr float kLightnessWeight = 0.1f;
  cv::Mat projection = cv::Mat::zeros(3, colorInputCount(ColorInputs::ABL), CV_32F);
  for (int q = 0; q < 4; ++q) {
    projection.at<float>(0, 2 * q) = kQuarter;                     // a of quarter q
    projection.at<float>(1, 2 * q + 1) = kQuarter;                 // b
    projection.at<float>(2, 8 + q) = kQuarter * kLightnessWeight;  // L
  }
  return projection;
}

Result<std::vector<float>> ShapeRatioExtractor::extract(const Segmentation& segmentation) const {
  const std::vector<cv::Point>& contour = segmentation.contour;
  if (contour.size() < 3) {
    return Error{ErrorCode::NoObject, "shape: the object contour has fewer than 3 points"};
  }
  // All three areas come from the same polygon (the contour through pixel centres), so a
  // perfect rectangle gives exactly 1 and not slightly more.
  const double area = cv::contourArea(contour);
  const cv::RotatedRect rectangle = cv::minAreaRect(contour);
  cv::Point2f center;
  float radius = 0;
  cv::minEnclosingCircle(contour, center, radius);
  const double rectangle_area = static_cast<double>(rectangle.size.area());
  const double circle_area =
      std::numbers::pi * static_cast<double>(radius) * static_cast<double>(radius);
  if (area <= 0 || rectangle_area <= 0 || circle_area <= 0) {
    return Error{ErrorCode::NoObject, "shape: the object has no area"};
  }
  return std::vector<float>{static_cast<float>(std::min(1.0, area / rectangle_area)),
                            static_cast<float>(std::min(1.0, area / circle_area))};
}

}  // namespace hybridcat::vision
