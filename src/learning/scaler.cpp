#include "hybridcat/learning/scaler.h"

#include <cmath>

namespace hybridcat::learning {

StandardScaler StandardScaler::fit(const cv::Mat& samples) {
  StandardScaler scaler;
  scaler.mean.create(1, samples.cols, CV_32F);
  scaler.scale.create(1, samples.cols, CV_32F);
  for (int c = 0; c < samples.cols; ++c) {
    double sum = 0;
    for (int r = 0; r < samples.rows; ++r) sum += static_cast<double>(samples.at<float>(r, c));
    const double mean = sum / samples.rows;
    double squares = 0;
    for (int r = 0; r < samples.rows; ++r) {
      const double d = static_cast<double>(samples.at<float>(r, c)) - mean;
      squares += d * d;
    }
    const double deviation = std::sqrt(squares / samples.rows);
    scaler.mean.at<float>(c) = static_cast<float>(mean);
    scaler.scale.at<float>(c) = deviation > 1e-6 ? static_cast<float>(deviation) : 1.0f;
  }
  return scaler;
}

cv::Mat StandardScaler::transform(const cv::Mat& samples) const {
  cv::Mat out(samples.size(), CV_32F);
  for (int r = 0; r < samples.rows; ++r) {
    const auto* in = samples.ptr<float>(r);
    auto* o = out.ptr<float>(r);
    for (int c = 0; c < samples.cols; ++c) {
      o[c] = (in[c] - mean.at<float>(c)) / scale.at<float>(c);
    }
  }
  return out;
}

void StandardScaler::write(cv::FileStorage& storage, const std::string& node) const {
  storage << node << "{"
          << "mean" << mean << "scale" << scale << "}";
}

Result<StandardScaler> StandardScaler::read(const cv::FileNode& node) {
  if (node.empty() || !node.isMap()) {
    return Error{ErrorCode::ParseError, "the scaler node is missing"};
  }
  StandardScaler scaler;
  node["mean"] >> scaler.mean;
  node["scale"] >> scaler.scale;
  if (scaler.mean.empty() || scaler.mean.type() != CV_32F || scaler.mean.rows != 1 ||
      scaler.scale.size() != scaler.mean.size() || scaler.scale.type() != CV_32F) {
    return Error{ErrorCode::ParseError, "the scaler's mean and scale are not two equal 1 x D rows"};
  }
  for (int c = 0; c < scaler.mean.cols; ++c) {
    const float s = scaler.scale.at<float>(c);
    if (!(s > 0) || !std::isfinite(s) || !std::isfinite(scaler.mean.at<float>(c))) {
      return Error{ErrorCode::ParseError, "the scaler has a non-positive or non-finite entry"};
    }
  }
  return scaler;
}

}  // namespace hybridcat::learning
