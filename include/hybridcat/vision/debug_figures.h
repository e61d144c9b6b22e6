#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::vision {

/// The paper's figures of the feature extraction for one image, at the original resolution.
struct DebugFigures {
  cv::Mat silhouette;  ///< the object mask, white on black (paper: "the perceived silhouette")
  cv::Mat quarters;    ///< the silhouette with the quartered upright bounding box
  cv::Mat shape;       ///< the photo with contour, minimum-area rectangle and enclosing circle
};

/// Draws the figures of `segmentation` over `original` (the image it was found in).
DebugFigures drawDebugFigures(const cv::Mat& original, const Segmentation& segmentation);

/// The objects of one frame over `original`: each object's outline in a color of its own, its
/// number (its place in `objects`, from 1) and, where given, its caption beside the number.
cv::Mat drawSceneFigure(const cv::Mat& original,
                        const std::vector<Segmentation>& objects,
                        const std::vector<std::string>& captions = {});

/// Writes them as <directory>/<stem>_silhouette.png, _quarters.png and _shape.png and returns
/// the paths written.
Result<std::vector<std::string>> writeDebugFigures(const std::string& directory,
                                                   const std::string& stem,
                                                   const DebugFigures& figures);

}  // namespace hybridcat::vision
