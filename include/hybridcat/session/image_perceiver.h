#pragma once

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::session {

/// Turns pictures into a store's feature values. Perception is built by `make` only when the
/// first picture arrives, so sessions fed vectors never load models, and it is refused when
/// its features are not the store's.
class ImagePerceiver {
 public:
  using Factory = std::function<Result<vision::Perception>()>;
  ImagePerceiver(Factory make, Schema store_schema);

  /// What perception saw of the object in `image` (its features in percept.featureValues());
  /// `warning` is called when perception saw other object-like regions and took the largest.
  Result<vision::Percept> perceive(const std::string& name,
                                   const cv::Mat& image,
                                   const std::function<void(const std::string&)>& warning);

  /// Every object in `image` (vision::Perception::perceiveAll()), left to right: the order in
  /// which a session takes them.
  Result<std::vector<vision::Percept>> perceiveAll(const std::string& name, const cv::Mat& image);

  /// The perception in use: null until the first picture has been perceived.
  const vision::Perception* perception() const { return perception_.get(); }

  /// The feature values of the object in `image`, as perceive() finds them.
  Result<std::vector<double>> features(const std::string& name,
                                       const cv::Mat& image,
                                       const std::function<void(const std::string&)>& warning);

 private:
  // Builds perception on first use and checks its features against the store's.
  Status ready(const std::string& name);

  Factory make_;
  Schema store_schema_;
  std::shared_ptr<const vision::Perception> perception_;
};

}  // namespace hybridcat::session
