#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/schema.h"

namespace hybridcat::knowledge {

/// The attribute weights of equation 1: one per feature, then the experience weight
/// (paper: Dynamic Weight Adaption). They start at 1, never fall below 0, and always sum to
/// the number of attributes.
class Weights {
 public:
  explicit Weights(std::size_t feature_count) : values_(feature_count + 1, 1.0) {}

  std::size_t size() const { return values_.size(); }
  std::size_t experienceIndex() const { return values_.size() - 1; }
  double operator[](std::size_t attribute) const { return values_[attribute]; }
  std::span<const double> values() const { return values_; }
  /// The constant sum of the weights.
  double total() const { return static_cast<double>(values_.size()); }

  /// Lowers `attribute` by delta (or by what is left of it, so it stays >= 0) and spreads the
  /// same amount equally over the other attributes. Returns the amount moved.
  double decrease(std::size_t attribute, double delta);
  /// Like decrease(), but the amount goes to the other features only; the experience weight
  /// keeps its value. `feature` must not be the experience.
  double decreaseAmongFeatures(std::size_t feature, double delta);
  /// Gives every feature the mean of the feature weights; the experience weight keeps its
  /// value. Returns whether any weight changed.
  bool equalizeFeatures();

  /// Shares what the features weigh together in proportion to `shares` (one per feature,
  /// >= 0, not all 0); the experience weight keeps its value. Returns whether any changed.
  bool shareFeatures(std::span<const double> shares);
  /// Replaces all values; they must be >= 0 and sum to total() (used when loading a store).
  bool assign(std::span<const double> values);

  bool operator==(const Weights&) const = default;

 private:
  std::vector<double> values_;
};

/// What each weight weighs: the features' names, then "experience".
std::vector<std::string> weightNames(const Schema& schema);

}  // namespace hybridcat::knowledge
