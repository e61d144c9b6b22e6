#include "hybridcat/vision/debug_figures.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hybridcat::vision {

DebugFigures drawDebugFigures(const cv::Mat& original, const Segmentation& segmentation) {
  const double to_original = 1.0 / segmentation.scale;
  DebugFigures figures;
  cv::Mat mask;
  cv::resize(segmentation.mask, mask, original.size(), 0, 0, cv::INTER_NEAREST);
  figures.silhouette = mask;

  cv::cvtColor(mask, figures.quarters, cv::COLOR_GRAY2BGR);
  const cv::Rect& b = segmentation.box;
  const cv::Rect box(cvRound(b.x * to_original), cvRound(b.y * to_original),
                     cvRound(b.width * to_original), cvRound(b.height * to_original));
  const cv::Scalar red(0, 0, 255);
  const int thickness = std::max(1, original.cols / 320);
  cv::rectangle(figures.quarters, box, red, thickness);
  // The split the color extractor uses: the middle column and row of the working box, whole
  // pixels of it.
  const int half_width = b.width / 2;
  const int half_height = b.height / 2;
  const int mid_x = cvRound((b.x + half_width) * to_original);
  const int mid_y = cvRound((b.y + half_height) * to_original);
  cv::line(figures.quarters, {mid_x, box.y}, {mid_x, box.y + box.height}, red, thickness);
  cv::line(figures.quarters, {box.x, mid_y}, {box.x + box.width, mid_y}, red, thickness);

  figures.shape = original.clone();
  const std::vector<cv::Point> contour = toOriginal(segmentation.contour, segmentation.scale);
  cv::polylines(figures.shape, std::vector<std::vector<cv::Point>>{contour}, true,
                cv::Scalar(255, 255, 255), thickness);
  cv::RotatedRect rectangle = cv::minAreaRect(segmentation.contour);
  rectangle.center *= to_original;
  rectangle.size.width *= static_cast<float>(to_original);
  rectangle.size.height *= static_cast<float>(to_original);
  cv::Point2f corners[4];
  rectangle.points(corners);
  for (int i = 0; i < 4; ++i) {
    cv::line(figures.shape, corners[i], corners[(i + 1) % 4], cv::Scalar(0, 200, 255), thickness);
  }
  cv::Point2f center;
  float radius = 0;
  cv::minEnclosingCircle(segmentation.contour, center, radius);
  cv::circle(figures.shape, center * to_original,
             cvRound(static_cast<double>(radius) * to_original), cv::Scalar(255, 128, 0),
             thickness);
  return figures;
}

Result<std::vector<std::string>> writeDebugFigures(const std::string& directory,
                                                   const std::string& stem,
                                                   const DebugFigures& figures) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return Error{ErrorCode::IoError, directory + ": cannot create: " + ec.message()};
  std::vector<std::string> written;
  const std::pair<const char*, const cv::Mat*> parts[] = {{"_silhouette.png", &figures.silhouette},
                                                          {"_quarters.png", &figures.quarters},
                                                          {"_shape.png", &figures.shape}};
  for (const auto& [suffix, image] : parts) {
    const std::string path = (std::filesystem::path(directory) / (stem + suffix)).string();
    if (!cv::imwrite(path, *image)) return Error{ErrorCode::IoError, path + ": cannot write"};
    written.push_back(path);
  }
  return written;
}

}  // namespace hybridcat::vision
