#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "hybridcat/vision/segmentation.h"

// The steps that finding one object and finding every object share.
namespace hybridcat::vision::detail {

/// The working image and its object-like pixels: the image reduced to the working size, the
/// distance to the background model thresholded, speckles opened away and pieces closed.
struct Foreground {
  cv::Mat image;  ///< the working image, 8-bit BGR
  double scale = 1.0;
  cv::Mat mask;  ///< CV_8U, 255 where the pixel stands out from the background
};
Foreground foregroundOf(const cv::Mat& image, const SegmentationOptions& options);

/// The region of `mask` with all its holes filled: everything not reachable from the image
/// border through background pixels.
cv::Mat filledRegion(const cv::Mat& mask);

/// The share of the image's outermost rows and columns that belong to `component` of
/// `labels` (CV_32S).
double borderShare(const cv::Mat& labels, int component);

/// GrabCut on a padded box around `mask`: definite object where the mask survives an erosion,
/// probable object and probable background near its edge, definite background beyond and on
/// `others` (other objects' pixels; may be empty). Empty when the mask has no inner part.
cv::Mat grabCutRefined(const cv::Mat& image,
                       const cv::Mat& mask,
                       int iterations,
                       const cv::Mat& others);

/// The contour's area over that of its convex hull (Segmentation::solidity).
double solidity(const std::vector<cv::Point>& contour);

}  // namespace hybridcat::vision::detail
