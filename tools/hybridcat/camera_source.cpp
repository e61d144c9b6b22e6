#include "camera_source.h"

#include <string>

#include "hybridcat/vision/image_input.h"

namespace hybridcat::cli {

Result<CameraSource> CameraSource::open(int index) {
  CameraSource source(index);
  if (!source.capture_->open(index) || !source.capture_->isOpened()) {
    return Error{ErrorCode::IoError,
                 "camera " + std::to_string(index) + ": cannot open (no such device?)"};
  }
  return source;
}

Result<cv::Mat> CameraSource::grab() {
  // Drivers queue a few frames; dropping them makes the frame the one seen at the key press.
  for (int i = 0; i < 4; ++i) capture_->grab();
  cv::Mat frame;
  if (!capture_->read(frame)) {
    return Error{ErrorCode::IoError, "camera " + std::to_string(index_) + ": no frame"};
  }
  return vision::checkedColorImage(frame, "camera " + std::to_string(index_));
}

}  // namespace hybridcat::cli
