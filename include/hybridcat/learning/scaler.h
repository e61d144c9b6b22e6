#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "hybridcat/core/result.h"

namespace hybridcat::learning {

/// Standardises classifier inputs: (x - mean) / scale per column. Fitted on the training set
/// and stored with the model, because OpenCV's own input scaling is fitted on the first batch
/// only and is not part of what a caller controls.
struct StandardScaler {
  cv::Mat mean;   ///< 1 x D, CV_32F
  cv::Mat scale;  ///< 1 x D, CV_32F, every entry > 0

  /// Mean and standard deviation of each column of `samples` (N x D, CV_32F, N >= 1); a
  /// constant column gets scale 1 so it passes through centred.
  static StandardScaler fit(const cv::Mat& samples);

  int inputCount() const { return mean.cols; }
  /// Scaled copy of `samples` (N x D, CV_32F).
  cv::Mat transform(const cv::Mat& samples) const;

  void write(cv::FileStorage& storage, const std::string& node) const;
  /// Reads a scaler written by write(); checks shapes and that every scale is positive.
  static Result<StandardScaler> read(const cv::FileNode& node);
};

}  // namespace hybridcat::learning
