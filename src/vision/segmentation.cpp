#include "hybridcat/vision/segmentation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "background_model.h"
#include "hybridcat/imaging/lab_tables.h"
#include "segmentation_steps.h"

namespace hybridcat::vision {
namespace {

int workingSize(const SegmentationOptions& options) {
  if (options.working_size > 0) return options.working_size;
  return options.mode == SegmentationMode::Fast ? 160 : 320;
}

// Diameter of the closing that joins an object's pieces: gaps between them are of a size in
// the scene, so by default the closing grows with the working image (5 pixels at 160, 11 at
// 320: about 3% of the longer side). The opening stays 3 pixels at any size, since the
// speckles it removes are single pixels of noise.
int closingDiameter(const SegmentationOptions& options) {
  if (options.closing > 0) return options.closing;
  return std::max(3, (workingSize(options) / 32) | 1);
}

}  // namespace

namespace detail {

// Highlights inside an object often match the background, hence the filling.
cv::Mat filledRegion(const cv::Mat& mask) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  cv::Mat outside = padded(cv::Rect(1, 1, mask.cols, mask.rows)) == 128;
  return ~outside;
}

double borderShare(const cv::Mat& labels, int component) {
  long on = 0;
  const long total = 2L * (labels.rows + labels.cols);
  for (int x = 0; x < labels.cols; ++x) {
    on += labels.at<int>(0, x) == component;
    on += labels.at<int>(labels.rows - 1, x) == component;
  }
  for (int y = 0; y < labels.rows; ++y) {
    on += labels.at<int>(y, 0) == component;
    on += labels.at<int>(y, labels.cols - 1) == component;
  }
  return static_cast<double>(on) / static_cast<double>(total);
}

}  // namespace detail

namespace {

struct Candidates {
  cv::Mat mask;       // the chosen region, holes filled
  int competing = 0;  // other regions at least competing_fraction as large
};

// The largest object-like region of `foreground`, or an empty mask.
Candidates largestRegion(const cv::Mat& foreground, const SegmentationOptions& options) {
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(foreground, labels, stats, centroids, 8);
  const double min_area = options.min_area_fraction * foreground.rows * foreground.cols;
  int best = -1;
  int best_area = 0;
  std::vector<int> areas;
  for (int c = 1; c < count; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    // A region running along most of the border is the background model failing (a table
    // edge, a second surface), not an object lying on it.
    if (detail::borderShare(labels, c) > 0.35) continue;
    areas.push_back(area);
    if (area > best_area) {
      best_area = area;
      best = c;
    }
  }
  Candidates result;
  if (best < 0) return result;
  // Every other region at least competing_fraction as large as the chosen one competes.
  for (int area : areas) {
    if (area >= options.competing_fraction * best_area) ++result.competing;
  }
  --result.competing;  // the chosen region itself
  result.mask = detail::filledRegion(labels == best);
  return result;
}

}  // namespace

namespace detail {

// Its cost grows with the box, so a box longer than kGrabCutSide is reduced first and the
// answer enlarged back; the edge it finds is smooth at that scale.
constexpr int kGrabCutSide = 96;

cv::Mat grabCutRefined(const cv::Mat& image,
                       const cv::Mat& mask,
                       int iterations,
                       const cv::Mat& others) {
  const cv::Rect box = cv::boundingRect(mask);
  const int pad = std::max(4, static_cast<int>(0.15 * std::max(box.width, box.height)));
  const cv::Rect roi =
      cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
      cv::Rect(0, 0, image.cols, image.rows);
  const double reduce =
      std::min(1.0, static_cast<double>(kGrabCutSide) / std::max(roi.width, roi.height));
  cv::Mat sub_image;
  cv::Mat sub_mask;
  cv::Mat sub_others;
  if (reduce < 1.0) {
    cv::resize(image(roi), sub_image, cv::Size(), reduce, reduce, cv::INTER_AREA);
    cv::resize(mask(roi), sub_mask, sub_image.size(), 0, 0, cv::INTER_AREA);
    sub_mask = sub_mask > 127;
    if (!others.empty()) {
      cv::resize(others(roi), sub_others, sub_image.size(), 0, 0, cv::INTER_AREA);
      sub_others = sub_others > 127;
    }
  } else {
    sub_image = image(roi).clone();
    sub_mask = mask(roi).clone();
    if (!others.empty()) sub_others = others(roi);
  }
  const cv::Rect small_box = cv::boundingRect(sub_mask);
  const int edge =
      std::max(2, static_cast<int>(0.06 * std::min(small_box.width, small_box.height)));
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * edge + 1, 2 * edge + 1));
  cv::Mat inner;
  cv::Mat outer;
  cv::erode(sub_mask, inner, kernel);
  cv::dilate(sub_mask, outer, kernel);
  if (cv::countNonZero(inner) == 0) return {};
  cv::Mat labels(sub_mask.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  labels.setTo(cv::GC_PR_BGD, outer);
  labels.setTo(cv::GC_PR_FGD, sub_mask);
  labels.setTo(cv::GC_FGD, inner);
  if (!sub_others.empty()) labels.setTo(cv::GC_BGD, sub_others & ~inner);
  cv::Mat background_model;
  cv::Mat foreground_model;
  // GrabCut seeds its colour models with k-means on the thread's cv::theRNG(), whose state
  // depends on whatever ran before on that thread. A fixed state makes the same image give
  // the same mask every time, on any thread.
  cv::theRNG().state = 0x9E3779B97F4A7C15ULL;
  cv::grabCut(sub_image, labels, cv::Rect(), background_model, foreground_model, iterations,
              cv::GC_INIT_WITH_MASK);
  cv::Mat object = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
  if (reduce < 1.0) {
    cv::resize(object, object, roi.size(), 0, 0, cv::INTER_LINEAR);
    object = object > 127;
  }
  cv::Mat refined = cv::Mat::zeros(mask.size(), CV_8U);
  object.copyTo(refined(roi));
  return refined;
}

}  // namespace detail

namespace {
constexpr EnumNames<SegmentationMode, 2> kSegmentationModeNames{
    "segmentation mode",
    {{{SegmentationMode::Accurate, "accurate"}, {SegmentationMode::Fast, "fast"}}}};
}  // namespace

const EnumNames<SegmentationMode, 2>& enumNames(SegmentationMode) { return kSegmentationModeNames; }
std::string_view toString(SegmentationMode mode) { return kSegmentationModeNames.name(mode); }

std::optional<Error> SegmentationOptions::validate() const {
  if (working_size != 0 && working_size < 32) {
    return Error{ErrorCode::InvalidArgument, "working_size must be 0 (automatic) or >= 32"};
  }
  if (!(border_fraction > 0 && border_fraction <= 0.25)) {
    return Error{ErrorCode::InvalidArgument, "border_fraction must be in (0, 0.25]"};
  }
  if (!(threshold > 0 && std::isfinite(threshold))) {
    return Error{ErrorCode::InvalidArgument, "threshold must be positive"};
  }
  if (!(shadow_tolerance >= 0 && shadow_tolerance < 1)) {
    return Error{ErrorCode::InvalidArgument, "shadow_tolerance must be in [0, 1)"};
  }
  if (!(shadow_texture >= 0 && std::isfinite(shadow_texture))) {
    return Error{ErrorCode::InvalidArgument, "shadow_texture must be 0 (off) or positive"};
  }
  if (!(darkening_weight >= 0 && darkening_weight <= 1)) {
    return Error{ErrorCode::InvalidArgument, "darkening_weight must be in [0, 1]"};
  }
  if (closing < 0) {
    return Error{ErrorCode::InvalidArgument, "closing must be 0 (automatic) or >= 1"};
  }
  if (!(min_area_fraction > 0 && min_area_fraction < 0.5)) {
    return Error{ErrorCode::InvalidArgument, "min_area_fraction must be in (0, 0.5)"};
  }
  if (!(competing_fraction > 0 && competing_fraction <= 1)) {
    return Error{ErrorCode::InvalidArgument, "competing_fraction must be in (0, 1]"};
  }
  if (!(split_ratio > 0 && split_ratio < 1)) {
    return Error{ErrorCode::InvalidArgument, "split_ratio must be in (0, 1)"};
  }
  if (!(color_split >= 0 && color_split < 1)) {
    return Error{ErrorCode::InvalidArgument, "color_split must be in [0, 1) (0: off)"};
  }
  if (!(concavity_split >= 0 && concavity_split < 1)) {
    return Error{ErrorCode::InvalidArgument, "concavity_split must be in [0, 1) (0: off)"};
  }
  if (grabcut_iterations < 1 || object_grabcut_iterations < 1) {
    return Error{ErrorCode::InvalidArgument, "GrabCut iterations must be >= 1"};
  }
  return std::nullopt;
}

namespace detail {

Foreground foregroundOf(const cv::Mat& image, const SegmentationOptions& options) {
  Foreground result;
  const int longer = std::max(image.cols, image.rows);
  const int target = workingSize(options);
  if (longer > target) {
    result.scale = static_cast<double>(target) / longer;
    cv::resize(image, result.image, cv::Size(), result.scale, result.scale, cv::INTER_AREA);
  } else {
    result.image = image;
  }
  imaging::ensureLabTables();
  cv::Mat lab8;
  cv::cvtColor(result.image, lab8, cv::COLOR_BGR2Lab);
  cv::Mat lab;
  lab8.convertTo(lab, CV_32F);
  cv::Mat bgr;
  result.image.convertTo(bgr, CV_32F);
  const cv::Mat distance = backgroundDistance(lab, bgr,
                                              {options.border_fraction, options.darkening_weight,
                                               options.shadow_tolerance, options.shadow_texture});
  result.mask = distance > options.threshold;
  const cv::Mat small = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  const int closing = closingDiameter(options);
  const cv::Mat medium = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(closing, closing));
  cv::morphologyEx(result.mask, result.mask, cv::MORPH_OPEN, small);
  cv::morphologyEx(result.mask, result.mask, cv::MORPH_CLOSE, medium);
  return result;
}

double solidity(const std::vector<cv::Point>& contour) {
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const double hull_area = cv::contourArea(hull);
  return hull_area > 0 ? std::min(1.0, cv::contourArea(contour) / hull_area) : 1.0;
}

}  // namespace detail

Result<Segmentation> segmentObject(const cv::Mat& image,
                                   const SegmentationOptions& options,
                                   std::string_view name) {
  if (auto error = options.validate()) return *error;
  std::string where(name);
  where += ": ";
  if (image.empty() || image.type() != CV_8UC3) {
    return Error{ErrorCode::InvalidInput, where + "segmentation needs an 8-bit BGR image"};
  }
  detail::Foreground found_foreground = detail::foregroundOf(image, options);
  Segmentation result;
  result.image = found_foreground.image;
  result.scale = found_foreground.scale;
  const cv::Mat& foreground = found_foreground.mask;

  Candidates found = largestRegion(foreground, options);
  if (found.mask.empty()) {
    return Error{ErrorCode::NoObject,
                 where + "no object found: nothing stands out from the background"};
  }
  result.mask = found.mask;
  result.competing = found.competing;

  if (options.mode == SegmentationMode::Accurate) {
    cv::Mat refined =
        detail::grabCutRefined(result.image, result.mask, options.grabcut_iterations, {});
    if (!refined.empty()) {
      Candidates kept = largestRegion(refined, options);
      // GrabCut occasionally swallows a shadow or loses a pale object; a refinement that
      // changes the area by more than 40 percent is distrusted.
      if (!kept.mask.empty()) {
        const double before = cv::countNonZero(result.mask);
        const double after = cv::countNonZero(kept.mask);
        if (after > 0.6 * before && after < 1.4 * before) {
          result.mask = kept.mask;
          result.refined = true;
        }
      }
    }
  }

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(result.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) {
    return Error{ErrorCode::NoObject, where + "no object found: the object region has no contour"};
  }
  auto largest = std::max_element(
      contours.begin(), contours.end(),
      [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  result.contour = std::move(*largest);
  result.box = cv::boundingRect(result.contour);
  result.solidity = detail::solidity(result.contour);
  return result;
}

std::vector<cv::Point> toOriginal(const std::vector<cv::Point>& points, double scale) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const cv::Point& p : points) {
    out.emplace_back(cvRound((p.x + 0.5) / scale - 0.5), cvRound((p.y + 0.5) / scale - 0.5));
  }
  return out;
}

}  // namespace hybridcat::vision
