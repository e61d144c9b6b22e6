// segmentObjects(): every object of a frame, where segmentObject() takes the largest.

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hybridcat/vision/segmentation.h"
#include "segmentation_steps.h"

namespace hybridcat::vision {
namespace {

// The reconstruction by dilation of `marker` under `mask` (marker <= mask): every pixel
// raised to the highest level of the marker it is joined to through pixels of the mask at least
// that high. Each pass of a 3x3 dilation spreads one pixel; the image's size bounds the passes.
cv::Mat reconstructed(cv::Mat marker, const cv::Mat& mask) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat grown;
  const int passes = mask.rows + mask.cols;
  for (int pass = 0; pass < passes; ++pass) {
    cv::dilate(marker, grown, kernel);
    grown = cv::min(grown, mask);
    if (cv::countNonZero(grown != marker) == 0) break;
    std::swap(grown, marker);
  }
  return marker;
}

// The markers of the objects in one region (CV_8U, 255 inside): the h-maxima of the logarithm
// of its distance transform with h = -log(split_ratio), so that two peaks stay apart when the
// saddle between them lies below split_ratio times the lower one, whatever their size. The
// logarithm turns that ratio into a height. The reconstruction of (f - h) under f flattens
// every peak that rises less than h above its saddle; its regional maxima (the plateaus with
// no higher neighbour, found by a second reconstruction a hair lower) are the objects' cores.
cv::Mat objectCores(const cv::Mat& region, double split_ratio, double min_radius) {
  cv::Mat distance;
  cv::distanceTransform(region, distance, cv::DIST_L2, cv::DIST_MASK_5);
  cv::Mat f;
  cv::log(distance + 1.0, f);
  const double h = -std::log(split_ratio);
  const cv::Mat flattened = reconstructed(cv::max(f - h, 0.0), f);
  constexpr double kHair = 1e-3;
  const cv::Mat lower = reconstructed(cv::max(flattened - kHair, 0.0), flattened);
  cv::Mat cores = (flattened - lower) > 0.5 * kHair;
  // Cores of too small a radius are bumps of the outline, not objects.
  cores &= distance >= min_radius;
  return cores;
}

// The box around a mask's pixels, a few pixels wider on each side, inside the image: what the
// steps of one region work on, so that their cost is that of the region, not of the image.
cv::Rect paddedBox(const cv::Mat& mask) {
  constexpr int kPad = 2;
  const cv::Rect box = cv::boundingRect(mask);
  return cv::Rect(box.x - kPad, box.y - kPad, box.width + 2 * kPad, box.height + 2 * kPad) &
         cv::Rect(0, 0, mask.cols, mask.rows);
}

struct Region {
  cv::Mat mask;  // CV_8U, in the working image
};

// The parts of a region by its shape: split by watershed from its cores when it has more than
// one, the region itself otherwise.
std::vector<Region> splitByShape(const cv::Mat& image,
                                 const cv::Mat& region,
                                 const SegmentationOptions& options,
                                 double min_radius) {
  const cv::Rect roi = paddedBox(region);
  const cv::Mat local = region(roi);
  cv::Mat cores_labels;
  const int cores = cv::connectedComponents(objectCores(local, options.split_ratio, min_radius),
                                            cores_labels, 8) -
                    1;
  if (cores <= 1) return {Region{region.clone()}};
  // Markers: the cores 1..cores, the rest of the region for the flooding, which follows the
  // image's color edges. Outside the region is -1, which watershed never floods nor floods
  // from: a background marker would flood into an object without a core of its own and lose
  // it, where flooding from a neighbour's core keeps it (for the color split to take apart).
  cv::Mat markers = cores_labels.clone();
  markers.setTo(-1, local == 0);
  cv::Mat local_image = image(roi).clone();
  cv::watershed(local_image, markers);
  std::vector<Region> parts;
  for (int c = 1; c <= cores; ++c) {
    Region part{cv::Mat::zeros(region.size(), CV_8U)};
    cv::Mat inside = (markers == c) & local;
    inside.copyTo(part.mask(roi));
    parts.push_back(std::move(part));
  }
  return parts;
}

// How much of the region's outline a part of it lies on: an object of a pile shows some of its
// outline, a highlight or a print inside an object none.
double outlineShare(const cv::Mat& part, const cv::Mat& region) {
  cv::Mat inner;
  cv::erode(region, inner, cv::Mat());
  const cv::Mat outline = region & ~inner;
  const double total = cv::countNonZero(outline);
  return total == 0 ? 0.0 : cv::countNonZero(outline & part) / total;
}

// How deep the valley between two clusters is: the samples projected on the line through the
// centres, in a histogram smoothed over three bins; the lowest bin between the centres over the
// lower of the two highest bins on either side. Near 0: two colors; near 1: one surface
// shading gradually from one to the other.
double valleyDepth(const cv::Mat& samples, const cv::Mat& centres) {
  constexpr int kBins = 40;
  cv::Mat axis = centres.row(1) - centres.row(0);
  const double length = cv::norm(axis);
  if (length == 0) return 1.0;
  axis /= length;
  // Positions along the axis: the first centre at bin 10, the second at bin 30. One pass over
  // the samples' floats: a matrix expression per sample cost more than the k-means.
  const int dims = samples.cols;
  const auto* origin = centres.ptr<float>(0);
  const auto* direction = axis.ptr<float>(0);
  std::vector<double> histogram(kBins, 0.0);
  for (int i = 0; i < samples.rows; ++i) {
    const auto* sample = samples.ptr<float>(i);
    double along = 0.0;
    for (int k = 0; k < dims; ++k) {
      along += static_cast<double>(sample[k] - origin[k]) * static_cast<double>(direction[k]);
    }
    const int bin = static_cast<int>(std::floor(10 + 20 * (along / length)));
    if (bin >= 0 && bin < kBins) histogram[static_cast<std::size_t>(bin)] += 1;
  }
  std::vector<double> smooth(kBins, 0.0);
  for (int b = 1; b + 1 < kBins; ++b) {
    const auto u = static_cast<std::size_t>(b);
    smooth[u] = (histogram[u - 1] + histogram[u] + histogram[u + 1]) / 3;
  }
  const auto begin = smooth.begin();
  const double low = *std::min_element(begin + 10, begin + 31);
  const double left = *std::max_element(begin, begin + 21);
  const double right = *std::max_element(begin + 20, smooth.end());
  const double peak = std::min(left, right);
  return peak <= 0 ? 1.0 : low / peak;
}

// Splits a region between its colors (docs/perception.md, P14) when its pixels form two
// clusters of (a, b, L/2) with a valley between them: valleyDepth() below `color_split`. Each
// coherent piece of a cluster (opened, at least `min_area` pixels, on at least a tenth of the
// region's outline) seeds one part, and the parts' borders follow the image's color edges
// (watershed). Shading changes a surface's color gradually and leaves no valley; a highlight or
// a print lies inside its object, off the outline. The region itself when it is one color.
std::vector<Region> splitByColor(const cv::Mat& image,
                                 const cv::Mat& lab,
                                 const Region& region,
                                 const SegmentationOptions& options,
                                 double min_area) {
  if (options.color_split <= 0) return {region};
  const cv::Rect roi = paddedBox(region.mask);
  const cv::Mat local = region.mask(roi);
  const cv::Mat local_lab = lab(roi);
  std::vector<cv::Point> pixels;
  cv::findNonZero(local, pixels);
  if (static_cast<double>(pixels.size()) < 2 * min_area) return {region};
  cv::Mat samples(static_cast<int>(pixels.size()), 3, CV_32F);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const cv::Vec3f& v = local_lab.at<cv::Vec3f>(pixels[i]);
    auto* row = samples.ptr<float>(static_cast<int>(i));
    row[0] = v[1];
    row[1] = v[2];
    row[2] = 0.5f * v[0];
  }
  // Two colors, or in a pile of three or more the two of three with the deepest valley
  // between them (the third, between or beside them, fills in a valley of two means).
  cv::Mat assignment;
  std::array<int, 2> pair{0, 1};
  bool split = false;
  for (int k = 2; k <= 3 && !split; ++k) {
    cv::Mat centres;
    cv::theRNG().state = 0x2545F4914F6CDD1DULL;  // the same image gives the same split
    cv::kmeans(samples, k, assignment,
               cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 0.5), 1,
               cv::KMEANS_PP_CENTERS, centres);
    double deepest = 1.0;
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        cv::Mat two;
        cv::vconcat(centres.row(i), centres.row(j), two);
        // Colors closer than this (8-bit L*a*b units) are one color whatever the histogram
        // says.
        constexpr double kLeastColorDistance = 10.0;
        if (cv::norm(centres.row(i), centres.row(j)) < kLeastColorDistance) continue;
        const double valley = valleyDepth(samples, two);
        if (valley < deepest) {
          deepest = valley;
          pair = {i, j};
        }
      }
    }
    split = deepest < options.color_split;
  }
  if (!split) return {region};
  cv::Mat markers = cv::Mat::zeros(local.size(), CV_32S);
  int seeds = 0;
  for (int c : pair) {
    cv::Mat cluster = cv::Mat::zeros(local.size(), CV_8U);
    for (int i = 0; i < samples.rows; ++i) {
      if (assignment.at<int>(i) == c) cluster.at<uchar>(pixels[static_cast<std::size_t>(i)]) = 255;
    }
    cv::morphologyEx(cluster, cluster, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    cv::Mat pieces;
    cv::Mat stats;
    cv::Mat centroids;
    const int count = cv::connectedComponentsWithStats(cluster, pieces, stats, centroids, 8);
    for (int k = 1; k < count; ++k) {
      if (stats.at<int>(k, cv::CC_STAT_AREA) < min_area) continue;
      const cv::Mat piece = pieces == k;
      if (outlineShare(piece, local) < 0.1) continue;
      cv::Mat core;
      cv::erode(piece, core, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
      markers.setTo(++seeds, core);
    }
  }
  if (seeds < 2) return {region};
  markers.setTo(-1, local == 0);  // as in splitByShape(): the outside is never flooded
  const cv::Mat local_image = image(roi).clone();
  cv::watershed(local_image, markers);
  std::vector<Region> parts;
  for (int c = 1; c <= seeds; ++c) {
    Region part{cv::Mat::zeros(region.mask.size(), CV_8U)};
    part.mask(roi).setTo(255, (markers == c) & local);
    parts.push_back(std::move(part));
  }
  return parts;
}

// A region at least this solid is one object: the paper's shapes are convex or nearly so
// (an apple's dent keeps it above 0.96), while objects that touch or overlap meet at a notch.
// Splitting a region costs many times measuring it, so most regions skip the split.
constexpr double kConvexSolidity = 0.96;

double regionSolidity(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask(paddedBox(mask)).clone(), contours, cv::RETR_EXTERNAL,
                   cv::CHAIN_APPROX_SIMPLE);
  if (contours.size() != 1) return 0.0;  // pieces apart: not one convex object
  return detail::solidity(contours.front());
}

// Splits a region between two notches of its outline (docs/perception.md, P14). Two convex
// objects of one color lying broadly over each other leave splitByShape() no neck and
// splitByColor() no valley, but their outlines still cross at two notches. Of the notches
// deeper than `concavity_split` times the region's radius, the pair with the shortest cut for
// their depths is cut first; a cut is kept when it leaves two parts, each more convex than the
// region and none a sliver. Where the parts meet follows the image's edges near the cut
// (watershed from the parts less a band along it), since the hidden object's border is the
// outline of the one on top, not a straight line. The region itself when no cut holds.
std::vector<Region> splitByConcavities(const cv::Mat& image,
                                       const Region& region,
                                       const SegmentationOptions& options,
                                       double min_area) {
  if (options.concavity_split <= 0) return {region};
  const cv::Rect roi = paddedBox(region.mask);
  const cv::Mat local = region.mask(roi);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(local.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.size() != 1 || contours.front().size() < 8) return {region};
  const std::vector<cv::Point>& contour = contours.front();
  std::vector<cv::Vec4i> defects;
  try {
    std::vector<int> hull;
    cv::convexHull(contour, hull, false, false);
    if (hull.size() < 3) return {region};
    cv::convexityDefects(contour, hull, defects);
  } catch (const cv::Exception&) {
    return {region};  // an outline that crosses itself has no defects OpenCV can measure
  }
  const double area = cv::countNonZero(local);
  const double min_depth = options.concavity_split * std::sqrt(area / CV_PI);
  std::vector<std::pair<cv::Point, double>> notches;
  for (const cv::Vec4i& d : defects) {
    const double depth = d[3] / 256.0;  // fixed point, 8 fractional bits
    if (depth >= min_depth) notches.emplace_back(contour[static_cast<std::size_t>(d[2])], depth);
  }
  if (notches.size() < 2) return {region};
  struct Cut {
    double cost;
    cv::Point from, to;
  };
  std::vector<Cut> cuts;
  for (std::size_t i = 0; i < notches.size(); ++i) {
    for (std::size_t j = i + 1; j < notches.size(); ++j) {
      const double length = cv::norm(notches[i].first - notches[j].first);
      cuts.push_back(
          {length / (notches[i].second + notches[j].second), notches[i].first, notches[j].first});
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.cost < b.cost; });
  const double whole = detail::solidity(contour);
  const double least_part = std::max(min_area, 0.1 * area);
  constexpr std::size_t kCutsTried = 6;
  for (std::size_t c = 0; c < std::min(cuts.size(), kCutsTried); ++c) {
    cv::Mat cut = local.clone();
    cv::line(cut, cuts[c].from, cuts[c].to, cv::Scalar(0), 3);
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    const int count = cv::connectedComponentsWithStats(cut, labels, stats, centroids, 4);
    std::vector<int> sides;
    for (int k = 1; k < count; ++k) {
      if (stats.at<int>(k, cv::CC_STAT_AREA) >= least_part) sides.push_back(k);
    }
    if (sides.size() != 2) continue;
    const bool more_convex = std::all_of(
        sides.begin(), sides.end(), [&](int k) { return regionSolidity(labels == k) > whole; });
    if (!more_convex) continue;
    // Seeds: each side less a band along the cut, a fifth of the cut's length wide.
    cv::Mat band = cv::Mat::zeros(local.size(), CV_8U);
    const int width =
        std::max(3, static_cast<int>(std::lround(0.2 * cv::norm(cuts[c].from - cuts[c].to))));
    cv::line(band, cuts[c].from, cuts[c].to, cv::Scalar(255), width);
    cv::Mat markers = cv::Mat::zeros(local.size(), CV_32S);
    for (std::size_t s = 0; s < sides.size(); ++s) {
      markers.setTo(static_cast<int>(s) + 1, (labels == sides[s]) & ~band);
    }
    markers.setTo(-1, local == 0);  // as in splitByShape(): the outside is never flooded
    const cv::Mat local_image = image(roi).clone();
    cv::watershed(local_image, markers);
    std::vector<Region> parts;
    for (int k = 1; k <= 2; ++k) {
      Region part{cv::Mat::zeros(region.mask.size(), CV_8U)};
      part.mask(roi).setTo(255, (markers == k) & local);
      parts.push_back(std::move(part));
    }
    return parts;
  }
  return {region};
}

// The objects of a region: split by its shape, or where its shape says nothing by its colors,
// or where neither does between two notches of its outline, and each part split again, up to
// `depth` times (a pile of three is split twice). Parts smaller than `min_area` are dropped.
void splitObjects(const cv::Mat& image,
                  const cv::Mat& lab,
                  Region region,
                  const SegmentationOptions& options,
                  double min_area,
                  double min_radius,
                  int depth,
                  std::vector<Region>& out) {
  if (depth > 0 && regionSolidity(region.mask) < kConvexSolidity) {
    std::vector<Region> parts = splitByShape(image, region.mask, options, min_radius);
    if (parts.size() < 2) parts = splitByColor(image, lab, region, options, min_area);
    if (parts.size() < 2) parts = splitByConcavities(image, region, options, min_area);
    if (parts.size() >= 2) {
      for (Region& part : parts) {
        if (cv::countNonZero(part.mask) < min_area) continue;
        splitObjects(image, lab, std::move(part), options, min_area, min_radius, depth - 1, out);
      }
      return;
    }
  }
  out.push_back(std::move(region));
}

// An object that meets another may be partly hidden by it, and the bite changes its outline's
// area ratios, which are all the shape feature sees. The paper's shapes are convex, so the
// convex hull of what is visible is the best guess at the whole outline: the contour of such
// an object becomes its hull (Segmentation::completed). Its mask, which color reads, stays what
// is visible. An object on top keeps its outline, since its hull is itself.
void completeWhereHidden(std::vector<Segmentation>& objects) {
  std::vector<cv::Mat> grown(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    cv::dilate(objects[i].mask, grown[i],
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const cv::Rect& b = objects[i].box;
    const cv::Rect near(b.x - 3, b.y - 3, b.width + 6, b.height + 6);
    bool meets = false;
    for (std::size_t j = 0; j < objects.size() && !meets; ++j) {
      if (j == i || (near & objects[j].box).area() == 0) continue;
      meets = cv::countNonZero(grown[i] & objects[j].mask) > 0;
    }
    if (!meets) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(objects[i].contour, hull);
    objects[i].contour = std::move(hull);
    objects[i].completed = true;
  }
}

}  // namespace

Result<std::vector<Segmentation>> segmentObjects(const cv::Mat& image,
                                                 const SegmentationOptions& options,
                                                 std::string_view name) {
  if (auto error = options.validate()) return *error;
  std::string where(name);
  where += ": ";
  if (image.empty() || image.type() != CV_8UC3) {
    return Error{ErrorCode::InvalidInput, where + "segmentation needs an 8-bit BGR image"};
  }
  const detail::Foreground foreground = detail::foregroundOf(image, options);
  const double min_area = options.min_area_fraction * foreground.mask.rows * foreground.mask.cols;
  // An object's core must be wider than the smallest object's half radius.
  const double min_radius = 0.5 * std::sqrt(min_area / CV_PI);

  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(foreground.mask, labels, stats, centroids, 8);
  cv::Mat lab;
  if (options.color_split > 0) {
    cv::Mat lab8;
    cv::cvtColor(foreground.image, lab8, cv::COLOR_BGR2Lab);
    lab8.convertTo(lab, CV_32F);
  }
  std::vector<Region> regions;
  for (int c = 1; c < count; ++c) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < min_area) continue;
    // As in segmentObject(): a region along most of the border is the background model failing.
    if (detail::borderShare(labels, c) > 0.35) continue;
    // A pile of up to five objects is taken apart.
    constexpr int kSplits = 4;
    splitObjects(foreground.image, lab, Region{detail::filledRegion(labels == c)}, options,
                 min_area, min_radius, kSplits, regions);
  }
  if (regions.empty()) {
    return Error{ErrorCode::NoObject,
                 where + "no object found: nothing stands out from the background"};
  }

  cv::Mat all = cv::Mat::zeros(foreground.mask.size(), CV_8U);
  for (const Region& region : regions) all |= region.mask;
  std::vector<Segmentation> objects;
  for (const Region& region : regions) {
    Segmentation object;
    object.image = foreground.image;
    object.scale = foreground.scale;
    object.mask = region.mask;
    if (options.mode == SegmentationMode::Accurate) {
      const cv::Mat others = all & ~region.mask;
      const cv::Mat refined = detail::grabCutRefined(foreground.image, region.mask,
                                                     options.object_grabcut_iterations, others);
      if (!refined.empty()) {
        // The same sanity check as for one object: a refinement that changes the area by
        // more than 40 percent is distrusted.
        const cv::Mat kept = detail::filledRegion(refined & ~others);
        const double before = cv::countNonZero(region.mask);
        const double after = cv::countNonZero(kept);
        if (after > 0.6 * before && after < 1.4 * before) {
          object.mask = kept;
          object.refined = true;
        }
      }
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(object.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    auto largest = std::max_element(
        contours.begin(), contours.end(),
        [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
    // Only the largest piece is the object: the mask is redrawn from it, so that features
    // see what the contour outlines.
    object.mask = cv::Mat::zeros(object.mask.size(), CV_8U);
    cv::drawContours(object.mask, contours,
                     static_cast<int>(std::distance(contours.begin(), largest)), cv::Scalar(255),
                     cv::FILLED);
    object.contour = std::move(*largest);
    object.box = cv::boundingRect(object.contour);
    object.solidity = detail::solidity(object.contour);
    objects.push_back(std::move(object));
  }
  if (objects.empty()) {
    return Error{ErrorCode::NoObject, where + "no object found: no region has a contour"};
  }
  completeWhereHidden(objects);
  std::sort(objects.begin(), objects.end(), [](const Segmentation& a, const Segmentation& b) {
    const double ax = a.box.x + 0.5 * a.box.width;
    const double bx = b.box.x + 0.5 * b.box.width;
    if (ax != bx) return ax < bx;
    return a.box.y + 0.5 * a.box.height < b.box.y + 0.5 * b.box.height;
  });
  return objects;
}

}  // namespace hybridcat::vision
