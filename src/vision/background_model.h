#pragma once

#include <opencv2/core.hpp>

namespace hybridcat::vision::detail {

/// How the distance to the background is weighed (see SegmentationOptions).
struct DistanceWeights {
  double border_fraction = 0.05;
  double darkening_weight = 0.5;
  double shadow_tolerance = 0.08;
  double shadow_texture = 0.0;
};

/// How far each pixel is from a background modelled on the image border. Per channel of
/// `lab` (CV_32FC3, OpenCV's 8-bit L*a*b scaling) and of `bgr` (CV_32FC3, 0..255) a quadratic
/// surface in x and y is fitted by least squares to the border pixels, and refitted once
/// without the outliers (an object touching the border). Distances are in units of the
/// border residual's robust spread (1.4826 x median absolute deviation) per Lab channel, with
/// darkening weighted by `darkening_weight` and brightening by 0.5.
///
/// A pixel darker than the model by the same factor in all three BGR channels (within
/// `shadow_tolerance` of that factor) is a cast shadow on the table, not an object, and gets
/// distance 0: shadows scale light, objects change its color. Only factors of at least 0.45
/// count: a darker patch with the table's chromaticity is an object of the table's hue. With
/// `shadow_texture` > 0, a would-be shadow pixel whose 5x5 median absolute Laplacian of L
/// (counting 0 where the Laplacian reaches outside the would-be shadow) exceeds that many times
/// the border's median is object too: shadows keep the table's texture.
cv::Mat backgroundDistance(const cv::Mat& lab, const cv::Mat& bgr, const DistanceWeights& weights);

}  // namespace hybridcat::vision::detail
