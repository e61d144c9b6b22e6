#include "hybridcat/knowledge/weights.h"

#include <algorithm>
#include <cmath>

namespace hybridcat::knowledge {

double Weights::decrease(std::size_t attribute, double delta) {
  const double moved = std::min(delta, values_[attribute]);
  if (moved <= 0.0 || values_.size() < 2) return 0.0;
  const double share = moved / static_cast<double>(values_.size() - 1);
  for (std::size_t i = 0; i < values_.size(); ++i) {
    values_[i] += (i == attribute) ? -moved : share;
  }
  // Rounding may leave a tiny negative remainder where the whole weight was moved.
  values_[attribute] = std::max(0.0, values_[attribute]);
  return moved;
}

double Weights::decreaseAmongFeatures(std::size_t feature, double delta) {
  const std::size_t features = experienceIndex();
  const double moved = std::min(delta, values_[feature]);
  if (moved <= 0.0 || features < 2) return 0.0;
  const double share = moved / static_cast<double>(features - 1);
  for (std::size_t i = 0; i < features; ++i) {
    values_[i] += (i == feature) ? -moved : share;
  }
  values_[feature] = std::max(0.0, values_[feature]);
  return moved;
}

bool Weights::equalizeFeatures() {
  const std::size_t features = experienceIndex();
  double sum = 0.0;
  for (std::size_t i = 0; i < features; ++i) sum += values_[i];
  const double mean = sum / static_cast<double>(features);
  bool changed = false;
  for (std::size_t i = 0; i < features; ++i) {
    changed |= values_[i] != mean;
    values_[i] = mean;
  }
  return changed;
}

bool Weights::shareFeatures(std::span<const double> shares) {
  const std::size_t features = experienceIndex();
  double feature_total = 0.0, share_total = 0.0;
  for (std::size_t i = 0; i < features; ++i) {
    feature_total += values_[i];
    share_total += shares[i];
  }
  if (!(share_total > 0.0)) return false;
  // A change below 1e-12 is rounding, and is not made: weights that move without being
  // reported as moved would let pairs cross a threshold unchecked (the merge check looks at
  // every pair only after a reported change).
  bool changed = false;
  for (std::size_t i = 0; i < features; ++i) {
    changed |= std::abs(feature_total * shares[i] / share_total - values_[i]) > 1e-12;
  }
  if (!changed) return false;
  for (std::size_t i = 0; i < features; ++i) values_[i] = feature_total * shares[i] / share_total;
  return true;
}

bool Weights::assign(std::span<const double> values) {
  if (values.size() != values_.size()) return false;
  double sum = 0.0;
  for (double v : values) {
    if (!(v >= 0.0) || !std::isfinite(v)) return false;
    sum += v;
  }
  if (std::abs(sum - total()) > 1e-9 * total()) return false;
  values_.assign(values.begin(), values.end());
  return true;
}

std::vector<std::string> weightNames(const Schema& schema) {
  std::vector<std::string> names;
  for (const auto& feature : schema.features()) names.push_back(feature.name);
  names.emplace_back("experience");
  return names;
}

}  // namespace hybridcat::knowledge
