#include "hybridcat/core/schema.h"

#include <cmath>
#include <set>

#include "name_rules.h"

namespace hybridcat {

Result<Schema> Schema::create(std::vector<Feature> features) {
  if (features.empty()) return Error{ErrorCode::InvalidArgument, "schema: no features"};
  std::set<std::string> feature_names;
  Schema schema;
  for (const Feature& feature : features) {
    if (auto problem = detail::nameProblem(feature.name, true); !problem.empty()) {
      return Error{ErrorCode::InvalidArgument,
                   "schema: feature name '" + feature.name + "' " + problem};
    }
    if (!feature_names.insert(feature.name).second) {
      return Error{ErrorCode::InvalidArgument, "schema: feature '" + feature.name + "' twice"};
    }
    if (feature.characteristics.empty()) {
      return Error{ErrorCode::InvalidArgument,
                   "schema: feature '" + feature.name + "' has no characteristics"};
    }
    std::set<std::string> names;
    for (const std::string& characteristic : feature.characteristics) {
      if (auto problem = detail::nameProblem(characteristic, false); !problem.empty()) {
        return Error{ErrorCode::InvalidArgument, "schema: characteristic '" + characteristic +
                                                     "' of '" + feature.name + "' " + problem};
      }
      if (!names.insert(characteristic).second) {
        return Error{ErrorCode::InvalidArgument, "schema: characteristic '" + characteristic +
                                                     "' twice in '" + feature.name + "'"};
      }
    }
    schema.offsets_.push_back(schema.value_count_);
    schema.value_count_ += feature.characteristics.size();
  }
  schema.features_ = std::move(features);
  return schema;
}

Schema Schema::sortingScenario() {
  return create({{"color", {"red", "green", "yellow", "brown"}},
                 {"shape", {"circular", "rectangular"}}})
      .value();
}

std::optional<std::size_t> Schema::findFeature(std::string_view name) const {
  for (std::size_t i = 0; i < features_.size(); ++i) {
    if (features_[i].name == name) return i;
  }
  return std::nullopt;
}

Status Schema::validateObject(std::span<const double> values) const {
  if (values.size() != value_count_) {
    return Error{ErrorCode::InvalidInput, "object has " + std::to_string(values.size()) +
                                              " values, the schema " + describe() + " needs " +
                                              std::to_string(value_count_)};
  }
  for (std::size_t f = 0; f < features_.size(); ++f) {
    for (std::size_t c = 0; c < width(f); ++c) {
      const double value = values[offsets_[f] + c];
      if (value >= 0.0 && value <= 1.0) continue;  // the common case builds no message
      const std::string where = features_[f].name + "_" + features_[f].characteristics[c];
      if (std::isnan(value)) return Error{ErrorCode::InvalidInput, "object: " + where + " is NaN"};
      return Error{ErrorCode::InvalidInput,
                   "object: " + where + " = " + std::to_string(value) + " is outside [0, 1]"};
    }
  }
  return Ok{};
}

Result<std::vector<std::size_t>> Schema::positionsIn(const Schema& wider) const {
  auto refuse = [&](const std::string& why) {
    return Error{ErrorCode::InvalidInput,
                 wider.describe() + " does not widen " + describe() + ": " + why};
  };
  if (wider.featureCount() != featureCount()) return refuse("other features");
  std::vector<std::size_t> positions;
  positions.reserve(value_count_);
  for (std::size_t f = 0; f < features_.size(); ++f) {
    const Feature& mine = features_[f];
    const Feature& theirs = wider.feature(f);
    if (mine.name != theirs.name)
      return refuse("'" + theirs.name + "' where '" + mine.name + "' was");
    std::size_t next = 0;  // characteristics of `theirs` not yet matched
    for (const std::string& characteristic : mine.characteristics) {
      while (next < theirs.characteristics.size() && theirs.characteristics[next] != characteristic)
        ++next;
      if (next == theirs.characteristics.size()) {
        return refuse("'" + mine.name + "' lost or moved '" + characteristic + "'");
      }
      positions.push_back(wider.offset(f) + next++);
    }
  }
  return positions;
}

std::string Schema::describe() const {
  std::string text;
  for (const Feature& feature : features_) {
    if (!text.empty()) text += ' ';
    text += feature.name + '(';
    for (std::size_t c = 0; c < feature.characteristics.size(); ++c) {
      if (c > 0) text += ',';
      text += feature.characteristics[c];
    }
    text += ')';
  }
  return text;
}

}  // namespace hybridcat
