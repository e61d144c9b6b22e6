#include "hybridcat/learning/novelty_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hybridcat::learning {
namespace {

// Row `r` of `inputs` projected: projection (P x D) times the row.
void project(const cv::Mat& projection, const float* row, double* out) {
  for (int p = 0; p < projection.rows; ++p) {
    const float* weights = projection.ptr<float>(p);
    double sum = 0.0;
    for (int d = 0; d < projection.cols; ++d)
      sum += static_cast<double>(weights[d]) * static_cast<double>(row[d]);
    out[p] = sum;
  }
}

double squaredDistance(const double* a, const float* b, int dims) {
  double sum = 0.0;
  for (int d = 0; d < dims; ++d) {
    const double diff = a[d] - static_cast<double>(b[d]);
    sum += diff * diff;
  }
  return sum;
}

// The smallest distance at which at least `quantile` of `distances` lie (nearest rank).
double quantileOf(std::vector<double> distances, double quantile) {
  std::sort(distances.begin(), distances.end());
  const auto rank =
      static_cast<std::size_t>(std::ceil(quantile * static_cast<double>(distances.size())));
  return distances[std::clamp<std::size_t>(rank, 1, distances.size()) - 1];
}

constexpr int kMaxDims = 16;  // read() refuses more projected dimensions

// The smallest threshold a class gets: its points may all coincide.
constexpr double kMinimumThreshold = 1e-6;

}  // namespace

std::optional<Error> NoveltyOptions::validate() const {
  if (!(quantile > 0.0 && quantile <= 1.0)) {
    return Error{ErrorCode::InvalidArgument, "the novelty quantile must be in (0, 1]"};
  }
  if (!(thinning >= 0.0 && std::isfinite(thinning))) {
    return Error{ErrorCode::InvalidArgument, "the novelty thinning must be finite and >= 0"};
  }
  if (!(site_scale > 0.0 && site_scale <= 1.0)) {
    return Error{ErrorCode::InvalidArgument, "the site examples' scale must be in (0, 1]"};
  }
  return std::nullopt;
}

Result<NoveltyModel> NoveltyModel::fit(const cv::Mat& inputs,
                                       const std::vector<int>& labels,
                                       const std::vector<int>& groups,
                                       int classes,
                                       const cv::Mat& projection,
                                       const NoveltyOptions& options) {
  if (auto error = options.validate()) return *error;
  if (inputs.type() != CV_32F || projection.type() != CV_32F || projection.empty() ||
      inputs.cols != projection.cols || static_cast<std::size_t>(inputs.rows) != labels.size() ||
      classes < 1 || (!groups.empty() && groups.size() != labels.size())) {
    return Error{ErrorCode::InvalidArgument,
                 "novelty: the inputs, labels and projection do not fit together"};
  }
  if (projection.rows > kMaxDims) {
    return Error{ErrorCode::InvalidArgument,
                 "novelty: the projection has more than " + std::to_string(kMaxDims) + " rows"};
  }
  const int dims = projection.rows;
  std::vector<int> per_class(static_cast<std::size_t>(classes), 0);
  for (int label : labels) {
    if (label < 0 || label >= classes) {
      return Error{ErrorCode::InvalidArgument, "novelty: a label is not one of the classes"};
    }
    ++per_class[static_cast<std::size_t>(label)];
  }
  for (int c = 0; c < classes; ++c) {
    if (per_class[static_cast<std::size_t>(c)] < 2) {
      return Error{ErrorCode::InvalidArgument,
                   "novelty: class " + std::to_string(c) + " has fewer than two examples"};
    }
  }
  cv::Mat projected(inputs.rows, dims, CV_64F);
  for (int r = 0; r < inputs.rows; ++r) {
    if (!cv::checkRange(inputs.row(r))) {
      return Error{ErrorCode::InvalidArgument, "novelty: a training input is not finite"};
    }
    project(projection, inputs.ptr<float>(r), projected.ptr<double>(r));
  }
  // Greedy thinning in row order: a point is kept unless a kept point of its class is nearer
  // than `thinning`.
  const double thinning2 = options.thinning * options.thinning;
  std::vector<int> kept;
  cv::Mat points(0, dims, CV_32F);
  for (int r = 0; r < inputs.rows; ++r) {
    const double* row = projected.ptr<double>(r);
    const int label = labels[static_cast<std::size_t>(r)];
    bool covered = false;
    for (std::size_t k = 0; k < kept.size() && !covered; ++k) {
      covered = labels[static_cast<std::size_t>(kept[k])] == label &&
                squaredDistance(row, points.ptr<float>(static_cast<int>(k)), dims) < thinning2;
    }
    if (covered && options.thinning > 0.0) continue;
    kept.push_back(r);
    cv::Mat point(1, dims, CV_32F);
    for (int d = 0; d < dims; ++d) point.at<float>(d) = static_cast<float>(row[d]);
    points.push_back(point);
  }
  // Each training point's distance to the nearest kept point of another object.
  const auto group_of = [&](int row) {
    return groups.empty() ? row : groups[static_cast<std::size_t>(row)];
  };
  std::vector<std::vector<double>> distances(static_cast<std::size_t>(classes));
  for (int r = 0; r < inputs.rows; ++r) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < points.rows; ++k) {
      if (group_of(kept[static_cast<std::size_t>(k)]) == group_of(r)) continue;
      nearest =
          std::min(nearest, squaredDistance(projected.ptr<double>(r), points.ptr<float>(k), dims));
    }
    if (std::isfinite(nearest)) {
      distances[static_cast<std::size_t>(labels[static_cast<std::size_t>(r)])].push_back(
          std::sqrt(nearest));
    }
  }
  NoveltyModel model;
  model.projection_ = projection.clone();
  model.points_ = points;
  for (int r : kept) model.classes_.push_back(labels[static_cast<std::size_t>(r)]);
  for (auto& class_distances : distances) {
    if (class_distances.empty()) {
      return Error{ErrorCode::InvalidArgument, "novelty: a class has only one object"};
    }
    model.thresholds_.push_back(
        std::max(kMinimumThreshold, quantileOf(std::move(class_distances), options.quantile)));
  }
  model.quantile_ = options.quantile;
  return model;
}

Status NoveltyModel::addSiteExamples(const cv::Mat& inputs,
                                     const std::vector<int>& labels,
                                     double site_scale,
                                     const std::vector<int>& groups) {
  if (!groups.empty() && groups.size() != labels.size()) {
    return Error{ErrorCode::InvalidArgument, "novelty: site example groups are not one per row"};
  }
  if (!(site_scale > 0.0 && site_scale <= 1.0)) {
    return Error{ErrorCode::InvalidArgument, "novelty: the site examples' scale must be in (0, 1]"};
  }
  if (inputs.type() != CV_32F || inputs.cols != inputCount() ||
      static_cast<std::size_t>(inputs.rows) != labels.size()) {
    return Error{ErrorCode::InvalidArgument, "novelty: site examples of the wrong shape"};
  }
  const int dims = projection_.rows;
  cv::Mat added(inputs.rows, dims, CV_32F);
  for (int r = 0; r < inputs.rows; ++r) {
    const int label = labels[static_cast<std::size_t>(r)];
    if (label < 0 || label >= static_cast<int>(thresholds_.size())) {
      return Error{ErrorCode::InvalidArgument, "novelty: a site example's label is no class"};
    }
    if (!cv::checkRange(inputs.row(r))) {
      return Error{ErrorCode::InvalidArgument, "novelty: a site example is not finite"};
    }
    double projected[kMaxDims];
    project(projection_, inputs.ptr<float>(r), projected);
    for (int d = 0; d < dims; ++d) added.at<float>(r, d) = static_cast<float>(projected[d]);
  }
  // The classes only site examples hold: none of the points there are now.
  std::vector<bool> held_by_training(thresholds_.size(), false);
  for (std::size_t k = 0; k < classes_.size(); ++k) {
    if (k >= site_.size() || site_[k] == 0)
      held_by_training[static_cast<std::size_t>(classes_[k])] = true;
  }
  auto group = [&](std::size_t r) { return groups.empty() ? static_cast<int>(r) : groups[r]; };
  for (std::size_t r = 0; r < labels.size(); ++r) {
    const auto label = static_cast<std::size_t>(labels[r]);
    if (held_by_training[label]) continue;
    double here[kMaxDims];
    for (int d = 0; d < dims; ++d)
      here[d] = static_cast<double>(added.at<float>(static_cast<int>(r), d));
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < labels.size(); ++q) {
      if (labels[q] != labels[r] || group(q) == group(r)) continue;
      nearest =
          std::min(nearest, squaredDistance(here, added.ptr<float>(static_cast<int>(q)), dims));
    }
    if (std::isfinite(nearest))
      thresholds_[label] = std::max(thresholds_[label], site_scale * std::sqrt(nearest));
  }
  points_.push_back(added);
  for (int label : labels) classes_.push_back(label);
  site_.resize(classes_.size() - labels.size(), 0);
  site_.resize(classes_.size(), 1);
  site_scale_ = site_scale;
  return Ok{};
}

Result<int> NoveltyModel::addClass(double threshold) {
  if (!(threshold > 0.0 && std::isfinite(threshold))) {
    return Error{ErrorCode::InvalidArgument, "novelty: a class's threshold must be above 0"};
  }
  thresholds_.push_back(threshold);
  return static_cast<int>(thresholds_.size()) - 1;
}

std::size_t NoveltyModel::siteExampleCount() const {
  return static_cast<std::size_t>(std::count(site_.begin(), site_.end(), 1));
}

Result<double> NoveltyModel::novelty(std::span<const float> inputs) const {
  auto found = nearest(inputs);
  if (!found) return found.error();
  return found->novelty;
}

Result<NoveltyModel::Nearest> NoveltyModel::nearest(std::span<const float> inputs) const {
  if (static_cast<int>(inputs.size()) != inputCount()) {
    return Error{ErrorCode::InvalidInput, "novelty: expected " + std::to_string(inputCount()) +
                                              " inputs, got " + std::to_string(inputs.size())};
  }
  for (float value : inputs) {
    if (!std::isfinite(value)) return Error{ErrorCode::InvalidInput, "novelty: non-finite input"};
  }
  double projected[kMaxDims];
  project(projection_, inputs.data(), projected);
  double best = std::numeric_limits<double>::infinity();
  int best_point = 0;
  for (int k = 0; k < points_.rows; ++k) {
    double d = squaredDistance(projected, points_.ptr<float>(k), projection_.rows);
    if (static_cast<std::size_t>(k) < site_.size() && site_[static_cast<std::size_t>(k)] != 0) {
      d *= site_scale_ * site_scale_;
    }
    if (d < best) {
      best = d;
      best_point = k;
    }
  }
  const auto point = static_cast<std::size_t>(best_point);
  Nearest found;
  found.label = classes_[point];
  found.novelty = std::sqrt(best) / thresholds_[static_cast<std::size_t>(found.label)];
  found.site = point < site_.size() && site_[point] != 0;
  return found;
}

void NoveltyModel::write(cv::FileStorage& storage, const std::string& node) const {
  cv::Mat classes(1, static_cast<int>(classes_.size()), CV_32S);
  for (std::size_t k = 0; k < classes_.size(); ++k) {
    classes.at<int>(static_cast<int>(k)) = classes_[k];
  }
  cv::Mat thresholds(1, static_cast<int>(thresholds_.size()), CV_64F);
  for (std::size_t c = 0; c < thresholds_.size(); ++c) {
    thresholds.at<double>(static_cast<int>(c)) = thresholds_[c];
  }
  storage << node << "{"
          << "quantile" << quantile_ << "projection" << projection_ << "thresholds" << thresholds
          << "classes" << classes << "points" << points_;
  // Only an adapted model has site examples, so the shipped file stays as it is.
  if (siteExampleCount() > 0) {
    cv::Mat site(1, static_cast<int>(site_.size()), CV_8U);
    for (std::size_t k = 0; k < site_.size(); ++k)
      site.at<unsigned char>(static_cast<int>(k)) = site_[k];
    storage << "site" << site << "site_scale" << site_scale_;
  }
  storage << "}";
}

Result<NoveltyModel> NoveltyModel::read(const cv::FileNode& node) {
  if (node.empty() || !node.isMap()) {
    return Error{ErrorCode::ParseError, "the novelty node is not a map"};
  }
  NoveltyModel model;
  cv::Mat thresholds;
  cv::Mat classes;
  node["quantile"] >> model.quantile_;
  node["projection"] >> model.projection_;
  node["thresholds"] >> thresholds;
  node["classes"] >> classes;
  node["points"] >> model.points_;
  const auto bad = [](const char* what) {
    return Error{ErrorCode::ParseError, std::string("the novelty model's ") + what};
  };
  if (!(model.quantile_ > 0.0 && model.quantile_ <= 1.0)) return bad("quantile is not in (0, 1]");
  if (model.projection_.type() != CV_32F || model.projection_.empty() ||
      model.projection_.rows > kMaxDims || !cv::checkRange(model.projection_)) {
    return bad("projection is not a finite matrix of at most 16 rows");
  }
  if (thresholds.type() != CV_64F || thresholds.rows != 1 || thresholds.cols < 1) {
    return bad("thresholds are not one row");
  }
  for (int c = 0; c < thresholds.cols; ++c) {
    const double t = thresholds.at<double>(c);
    if (!(t > 0.0) || !std::isfinite(t)) return bad("thresholds must be positive and finite");
    model.thresholds_.push_back(t);
  }
  if (model.points_.type() != CV_32F || model.points_.rows < 1 ||
      model.points_.cols != model.projection_.rows || !cv::checkRange(model.points_)) {
    return bad("points do not match the projection");
  }
  if (classes.type() != CV_32S || classes.rows != 1 || classes.cols != model.points_.rows) {
    return bad("classes are not one per point");
  }
  for (int k = 0; k < classes.cols; ++k) {
    const int c = classes.at<int>(k);
    if (c < 0 || c >= thresholds.cols) return bad("classes name a class without a threshold");
    model.classes_.push_back(c);
  }
  if (const cv::FileNode site = node["site"]; !site.empty()) {
    cv::Mat flags;
    site >> flags;
    if (flags.type() != CV_8U || flags.rows != 1 || flags.cols != model.points_.rows) {
      return bad("site flags are not one per point");
    }
    for (int k = 0; k < flags.cols; ++k) model.site_.push_back(flags.at<unsigned char>(k) != 0);
    node["site_scale"] >> model.site_scale_;
    if (!(model.site_scale_ > 0.0 && model.site_scale_ <= 1.0)) {
      return bad("site scale is not in (0, 1]");
    }
  }
  return model;
}

}  // namespace hybridcat::learning
