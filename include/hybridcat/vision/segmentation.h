#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"

namespace hybridcat::vision {

/// Accurate refines the background-model mask with GrabCut; Fast stops at the background model
/// and works on a smaller image (docs/perception.md has the measured trade-off).
enum class SegmentationMode { Accurate, Fast };
std::string_view toString(SegmentationMode mode);
/// The names of its values (core/enum_names.h): fromString<SegmentationMode>(name) parses one.
const EnumNames<SegmentationMode, 2>& enumNames(SegmentationMode);

/// How the object is separated from the table it lies on (paper: "Feature extraction": "a
/// preprocess identifies the contour of the object").
struct SegmentationOptions {
  SegmentationMode mode = SegmentationMode::Accurate;
  /// The image is reduced (area averaging) so its longer side is at most this many pixels
  /// before anything else; 0 picks 320 (Accurate) or 160 (Fast). Features are ratios and
  /// averages, so they hardly depend on it, and the cost falls with its square.
  int working_size = 0;
  /// Width of the image border that models the background, as a fraction of the shorter side.
  double border_fraction = 0.05;
  /// A pixel is object-like when its color distance to the background model exceeds this many
  /// robust standard deviations of the border's own variation (texture, noise).
  double threshold = 4.5;
  /// Weight of darkening against the background in the color distance (chroma weighs 1,
  /// brightening 0.5). In [0, 1]; low values lose dark objects on tables of a similar hue.
  double darkening_weight = 0.5;
  /// A pixel darker than the background by one factor in all of B, G and R, within this
  /// relative tolerance, is a cast shadow and never object. In [0, 1); 0 turns the test off.
  double shadow_tolerance = 0.08;
  /// When positive, a would-be shadow pixel whose neighbourhood is rougher in lightness than
  /// this many times the border's own texture is object (fur, grain, print), not shadow: a
  /// shadow darkens the table and keeps its texture. 0 (the default, with which the shipped
  /// models were trained) leaves the shadow test as it is; docs/perception.md P4 has what 3
  /// measures.
  double shadow_texture = 0.0;
  /// Diameter in pixels of the closing that joins an object's pieces before the regions are
  /// counted (P5): 0 picks about 1/32 of the working size (5 pixels at 160, 11 at 320), so a
  /// gap is bridged by its size in the scene whatever the mode; otherwise >= 1.
  int closing = 0;
  /// Candidate regions smaller than this fraction of the image are ignored.
  double min_area_fraction = 0.004;
  /// Another candidate at least this large relative to the chosen one is reported as competing.
  double competing_fraction = 0.3;
  /// GrabCut iterations in Accurate mode, >= 1.
  int grabcut_iterations = 2;
  /// segmentObjects(): GrabCut iterations per object in Accurate mode, >= 1. One, since with
  /// eight objects GrabCut is most of the cost and a second iteration changes the measured
  /// detection and accuracy by a few objects in a thousand (docs/perception.md, P14).
  int object_grabcut_iterations = 1;
  /// segmentObjects(): one region holds several objects when its distance transform has
  /// peaks whose saddle between them is below this fraction of the lower peak (two touching
  /// objects meet at a narrow neck). In (0, 1); higher splits more readily.
  double split_ratio = 0.9;
  /// segmentObjects(): a region whose pixels form two colors (2-means in a, b and half of L)
  /// is split between them when the histogram along the line through the two centres dips
  /// between them below this fraction of its lower peak (shading gives no such valley). In
  /// [0, 1); 0 turns the color split off.
  double color_split = 0.25;
  /// segmentObjects(): a region that neither its shape's necks nor its colors split is cut
  /// between two notches of its outline deeper than this fraction of its radius (the square
  /// root of its area over pi), where two objects of one color lie over each other, when the
  /// cut leaves two parts each more convex than the region. In [0, 1); 0 turns it off.
  double concavity_split = 0.1;

  std::optional<Error> validate() const;
};

/// The object found in an image. Everything is in the coordinates of `image`, the reduced
/// working image; multiply by 1 / scale for the original image's pixels.
struct Segmentation {
  cv::Mat image;                   ///< the working image, 8-bit BGR
  double scale = 1.0;              ///< working size / original size, <= 1
  cv::Mat mask;                    ///< CV_8U, 255 on the object, holes filled
  std::vector<cv::Point> contour;  ///< outer contour of the mask
  cv::Rect box;                    ///< upright bounding box of the contour
  /// Object-like regions that competed with the chosen one (0: the choice was clear).
  int competing = 0;
  /// Whether GrabCut refined the mask (Accurate mode, and its result passed the sanity check).
  bool refined = false;
  /// The mask's area over that of its convex hull. Single objects of the paper's shapes are
  /// above 0.95 (two touching discs 0.88); below 0.9, the region is likely several touching objects
  /// that could not be told apart, or an object partly hidden by another (segmentObjects() says
  /// which it suspects).
  double solidity = 1.0;
  /// segmentObjects(): the object meets another, which may hide part of it, so `contour` is the
  /// convex hull of its visible outline (what the shape feature reads); `mask` stays what is
  /// visible.
  bool completed = false;
};

/// Finds the one object in `image` (8-bit BGR, see checkedColorImage()). The background is
/// modelled from the image border: a smooth quadratic surface per L*a*b channel, which absorbs
/// vignetting and light gradients, with the border's own spread as the noise scale; pixels far
/// from it form candidate regions; the largest wins. Returns ErrorCode::NoObject, naming
/// `name`, when no candidate is large enough or the only candidates are the background itself.
Result<Segmentation> segmentObject(const cv::Mat& image,
                                   const SegmentationOptions& options,
                                   std::string_view name = "image");

/// Finds every object in `image`: the object-like regions of segmentObject(), each split
/// where its distance transform has several peaks (SegmentationOptions::split_ratio) along the
/// color edges between them (watershed), and refined by GrabCut in Accurate mode with the other
/// objects as definite background. The objects share one working image and are ordered left
/// to right by the centres of their boxes. ErrorCode::NoObject, naming `name`, when there is
/// none.
Result<std::vector<Segmentation>> segmentObjects(const cv::Mat& image,
                                                 const SegmentationOptions& options,
                                                 std::string_view name = "image");

/// The solidity under which a region is reported as possibly several objects.
inline constexpr double kSeveralObjectsSolidity = 0.9;

/// Points of the working image mapped back to the original image.
std::vector<cv::Point> toOriginal(const std::vector<cv::Point>& points, double scale);

}  // namespace hybridcat::vision
