#include "hybridcat/session/image_perceiver.h"

#include <utility>

namespace hybridcat::session {

ImagePerceiver::ImagePerceiver(Factory make, Schema store_schema)
    : make_(std::move(make)), store_schema_(std::move(store_schema)) {}

Status ImagePerceiver::ready(const std::string& name) {
  if (perception_) return Ok{};
  auto made = make_();
  if (!made) return made.error();
  if (made->schema() != store_schema_) {
    return Error{ErrorCode::InvalidInput, name + ": perception gives " + made->schema().describe() +
                                              ", but the store holds " + store_schema_.describe()};
  }
  perception_ = std::make_shared<const vision::Perception>(std::move(*made));
  return Ok{};
}

Result<std::vector<vision::Percept>> ImagePerceiver::perceiveAll(const std::string& name,
                                                                 const cv::Mat& image) {
  if (auto status = ready(name); !status) return status.error();
  return perception_->perceiveAll(image, name);
}

Result<vision::Percept> ImagePerceiver::perceive(
    const std::string& name,
    const cv::Mat& image,
    const std::function<void(const std::string&)>& warning) {
  if (auto status = ready(name); !status) return status.error();
  auto percept = perception_->perceive(image, name);
  if (!percept) return percept.error();
  if (percept->segmentation.competing > 0 && warning) {
    warning(name + ": " + std::to_string(percept->segmentation.competing) +
            " other object-like region(s) in view; the largest was taken");
  }
  return percept;
}

Result<std::vector<double>> ImagePerceiver::features(
    const std::string& name,
    const cv::Mat& image,
    const std::function<void(const std::string&)>& warning) {
  auto percept = perceive(name, image, warning);
  if (!percept) return percept.error();
  return percept->featureValues();
}

}  // namespace hybridcat::session
