#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat::learning {

/// How a NoveltyModel is fitted.
struct NoveltyOptions {
  /// Share of each class's training points that must lie within its threshold of another
  /// training point; in (0, 1]. The rest are the class's outliers, so 1 - quantile is roughly
  /// the share of a class's objects the model calls unknown.
  double quantile = 0.98;
  /// Training points closer than this to a kept point of their class are dropped, in the
  /// projected space: the model file stays small and a query fast without changing what is
  /// near (docs/perception.md, P12). 0 keeps every point.
  double thinning = 1.5;
  /// A site example's distance counts this fraction of itself (addSiteExamples()): pictures of
  /// the user's own objects in their own light speak for their neighbourhood more than renders
  /// do. In (0, 1]; 1 weighs them as renders.
  double site_scale = 0.5;

  std::optional<Error> validate() const;
};

/// "I do not know this": how far an input lies from what a classifier was trained on
/// (docs/perception.md, P12). Inputs are projected by a fixed matrix into a space of a few
/// dimensions (for color: the object's mean a, b and a tenth of its mean L), where the model
/// keeps the training points with their classes. An input's novelty is its distance to the
/// nearest training point over that point's class threshold: the distance within which the
/// class's own training points have another training point, at the quantile. Above 1 the input
/// is farther from the training data than nearly all of the class's own examples are.
///
/// Per class, because the classes are not equally dense: greens spread over a wide range of
/// hue, browns are packed into a small corner of a and b, and an orange is near the browns
/// by a distance that is ordinary among greens.
class NoveltyModel {
 public:
  /// `inputs` N x D (CV_32F, finite), `labels[i]` the class of row i in [0, classes),
  /// `projection` P x D (CV_32F): the space the distances are measured in. Every class needs
  /// at least two rows. Rows of one `groups` value are views of one object (e.g. its two
  /// segmentations): a row's distance to the training data is measured to the other objects'
  /// rows only, so that the thresholds are those of an object never seen. Empty: one object
  /// per row.
  static Result<NoveltyModel> fit(const cv::Mat& inputs,
                                  const std::vector<int>& labels,
                                  const std::vector<int>& groups,
                                  int classes,
                                  const cv::Mat& projection,
                                  const NoveltyOptions& options);

  /// Adds examples of a site (a user's own objects in their light, docs/perception.md, P13) as
  /// points of their classes, without thinning and without changing the thresholds: an input
  /// nearest to one of them is as known as one near a training point, and answered with its
  /// class. `inputs` N x inputCount() (CV_32F, finite), `labels` in [0, classes).
  /// Their distances count `site_scale` of themselves (NoveltyOptions::site_scale); the scale
  /// of the last call holds for every site example. A class that no training point holds (one
  /// addClass() made) takes as its threshold the largest (scaled) distance from one of its
  /// examples here to the nearest of its examples of another `groups` value (another
  /// photograph), when that is above its threshold: a class known from a handful of pictures
  /// is as wide as they are apart. `groups` as in fit(); empty: one photograph per row.
  Status addSiteExamples(const cv::Mat& inputs,
                         const std::vector<int>& labels,
                         double site_scale,
                         const std::vector<int>& groups = {});

  /// Adds a class that only site examples will hold (a color a person named, which no
  /// training render shows), with novelty 1 at `threshold`; returns its index. > 0 and finite.
  Result<int> addClass(double threshold);

  /// What the model says of one input: its novelty (0 on a point, 1 at the threshold of the
  /// nearest point's class), that point's class, and whether it is a site example.
  struct Nearest {
    double novelty = 0.0;
    int label = 0;
    bool site = false;
  };
  /// Wrong length or non-finite inputs are an InvalidInput error.
  Result<Nearest> nearest(std::span<const float> inputs) const;
  /// nearest()'s novelty alone.
  Result<double> novelty(std::span<const float> inputs) const;

  int inputCount() const { return projection_.cols; }
  std::size_t pointCount() const { return static_cast<std::size_t>(points_.rows); }
  std::size_t siteExampleCount() const;
  /// Per class, the distance at which its novelty is 1.
  const std::vector<double>& thresholds() const { return thresholds_; }
  double quantile() const { return quantile_; }
  double siteScale() const { return site_scale_; }

  /// Writes the model as node `node` of a cv::FileStorage, and reads one written so.
  void write(cv::FileStorage& storage, const std::string& node) const;
  /// Checks shapes, classes and that every threshold is positive and finite.
  static Result<NoveltyModel> read(const cv::FileNode& node);

 private:
  cv::Mat projection_;               // P x D
  cv::Mat points_;                   // K x P, the kept training points, projected
  std::vector<int> classes_;         // K: each point's class
  std::vector<unsigned char> site_;  // K, or empty: 1 for a site example
  std::vector<double> thresholds_;   // per class
  double quantile_ = 0.0;
  double site_scale_ = 1.0;
};

}  // namespace hybridcat::learning
