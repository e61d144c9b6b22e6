#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "hybridcat/core/result.h"

namespace hybridcat::cli {

/// A camera opened through OpenCV's videoio; grab() returns the newest frame, checked like an
/// image file.
class CameraSource {
 public:
  static Result<CameraSource> open(int index);
  Result<cv::Mat> grab();

 private:
  explicit CameraSource(int index)
      : index_(index), capture_(std::make_shared<cv::VideoCapture>()) {}
  int index_;
  std::shared_ptr<cv::VideoCapture> capture_;
};

}  // namespace hybridcat::cli
