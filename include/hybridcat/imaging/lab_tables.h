#pragma once

#include <mutex>
#include <opencv2/imgproc.hpp>

namespace hybridcat::imaging {

/// OpenCV builds its 8-bit L*a*b* lookup tables on the first conversion without a lock, so two
/// threads converting their first images at once both build them and one copy leaks. One
/// conversion on one thread first makes every later one, on any thread, only read them.
inline void ensureLabTables() {
  static std::once_flag once;
  std::call_once(once, [] {
    const cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(0, 0, 0));
    cv::Mat lab;
    cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  });
}

}  // namespace hybridcat::imaging
