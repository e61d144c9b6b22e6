#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat {

/// One feature of an object, e.g. color with the characteristics red, green, yellow, brown
/// (paper: Knowledge Representation). A perceived object gives one value in [0, 1] per
/// characteristic: the classifier's percentage for it.
struct Feature {
  std::string name;                          ///< No '_', ',' or white space (CSV: feature_char).
  std::vector<std::string> characteristics;  ///< At least one; no ',' or white space.

  bool operator==(const Feature&) const = default;
};

/// The features every object carries, in order. An object is one flat array of values: the
/// characteristics of the first feature, then those of the second, and so on.
class Schema {
 public:
  /// Validates names (non-empty, unique, CSV-safe) and that every feature has characteristics.
  static Result<Schema> create(std::vector<Feature> features);

  /// color {red, green, yellow, brown} and shape {circular, rectangular}: the paper's
  /// example scenario.
  static Schema sortingScenario();

  std::size_t featureCount() const { return features_.size(); }
  const Feature& feature(std::size_t index) const { return features_.at(index); }
  const std::vector<Feature>& features() const { return features_; }
  /// Index of the first value of feature `index` in the flat object array.
  std::size_t offset(std::size_t index) const { return offsets_.at(index); }
  /// Number of characteristics of feature `index`.
  std::size_t width(std::size_t index) const { return features_.at(index).characteristics.size(); }
  /// Total number of values in one object.
  std::size_t valueCount() const { return value_count_; }
  std::optional<std::size_t> findFeature(std::string_view name) const;

  /// Checks an object: its length, and that every value is a finite number in [0, 1]. The
  /// message names the feature and characteristic at fault.
  Status validateObject(std::span<const double> values) const;

  /// Where each of this schema's values lies in `wider`, when `wider` is this schema with
  /// characteristics added (the same features in the same order, each feature's
  /// characteristics in the same order with others among or after them): what a store is
  /// widened to when a person names a color the models did not know (docs/file_formats.md).
  /// The error names the first feature at which `wider` is no such widening.
  Result<std::vector<std::size_t>> positionsIn(const Schema& wider) const;

  /// "color(red,green,yellow,brown) shape(circular,rectangular)"
  std::string describe() const;

  bool operator==(const Schema&) const = default;

 private:
  std::vector<Feature> features_;
  std::vector<std::size_t> offsets_;
  std::size_t value_count_ = 0;
};

}  // namespace hybridcat
