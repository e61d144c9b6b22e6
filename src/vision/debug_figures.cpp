#include "hybridcat/vision/debug_figures.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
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

cv::Mat drawSceneFigure(const cv::Mat& original,
                        const std::vector<Segmentation>& objects,
                        const std::vector<std::string>& captions) {
  // Bright colors that stay apart from each other on most tables, repeated past eight.
  static const cv::Scalar kColors[] = {{255, 255, 255}, {0, 220, 255}, {255, 160, 0},
                                       {200, 0, 255},   {0, 255, 120}, {255, 0, 160},
                                       {0, 140, 255},   {255, 255, 0}};
  cv::Mat figure = original.clone();
  const int thickness = std::max(1, original.cols / 320);
  const double font_scale = std::max(0.4, original.cols / 1000.0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Segmentation& object = objects[i];
    const cv::Scalar& color = kColors[i % std::size(kColors)];
    const std::vector<cv::Point> contour = toOriginal(object.contour, object.scale);
    cv::polylines(figure, std::vector<std::vector<cv::Point>>{contour}, true, color, thickness);
    std::string label = std::to_string(i + 1);
    if (i < captions.size() && !captions[i].empty()) label += " " + captions[i];
    const cv::Rect box = cv::boundingRect(contour);
    int baseline = 0;
    const cv::Size text =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font_scale, thickness, &baseline);
    // Above the box where there is room, inside its top otherwise; a dark band keeps the text
    // readable on any table.
    const int y = box.y - 4 >= text.height ? box.y - 4 : box.y + text.height + 4;
    const int x = std::clamp(box.x, 0, std::max(0, figure.cols - text.width));
    cv::rectangle(figure, {x - 1, y - text.height - 2}, {x + text.width + 1, y + baseline},
                  cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(figure, label, {x, y}, cv::FONT_HERSHEY_SIMPLEX, font_scale, color, thickness,
                cv::LINE_AA);
  }
  return figure;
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
