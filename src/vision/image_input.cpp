#include "hybridcat/vision/image_input.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

namespace hybridcat::vision {

Result<cv::Mat> checkedColorImage(const cv::Mat& image, std::string_view name) {
  std::string where(name);
  where += ": ";
  if (image.empty()) return Error{ErrorCode::InvalidInput, where + "image is empty"};
  const std::string size = std::to_string(image.cols) + "x" + std::to_string(image.rows);
  if (image.cols < kMinImageSide || image.rows < kMinImageSide) {
    return Error{ErrorCode::InvalidInput, where + "image is " + size + " pixels; at least " +
                                              std::to_string(kMinImageSide) + "x" +
                                              std::to_string(kMinImageSide) + " is needed"};
  }
  if (static_cast<double>(image.cols) * image.rows > kMaxImagePixels) {
    return Error{ErrorCode::InvalidInput, where + "image is " + size +
                                              " pixels, more than the 40 megapixels accepted; "
                                              "scale it down first"};
  }
  if (image.depth() != CV_8U) {
    return Error{ErrorCode::InvalidInput, where + "image has " +
                                              std::to_string(8 * image.elemSize1()) +
                                              "-bit channels; perception needs 8 bits per channel"};
  }
  if (image.channels() == 1) {
    return Error{ErrorCode::InvalidInput,
                 where + "image is grayscale; color features need a color image"};
  }
  if (image.channels() == 4) {
    cv::Mat bgr;
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  if (image.channels() != 3) {
    return Error{ErrorCode::InvalidInput, where + "image has " + std::to_string(image.channels()) +
                                              " channels; perception needs 3 (BGR)"};
  }
  return image;
}

Result<cv::Mat> loadColorImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Error{ErrorCode::IoError, path + ": no such image file"};
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    return Error{ErrorCode::ParseError, path + ": file is empty, not an image"};
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Error{ErrorCode::ParseError, path + ": cannot decode image (" + e.err + ")"};
  }
  if (image.empty()) {
    return Error{ErrorCode::ParseError,
                 path + ": cannot decode image (corrupt, truncated or not an image format)"};
  }
  return checkedColorImage(image, path);
}

bool hasImageExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::set<std::string> known{".png", ".jpg", ".jpeg", ".bmp", ".ppm",
                                           ".pgm", ".tif", ".tiff", ".webp"};
  return known.count(extension) > 0;
}

}  // namespace hybridcat::vision
