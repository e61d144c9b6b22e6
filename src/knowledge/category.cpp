#include "hybridcat/knowledge/category.h"

#include <algorithm>

namespace hybridcat::knowledge {

Category Category::fromObject(CategoryId id,
                              const Schema& schema,
                              std::size_t action_count,
                              std::span<const double> values) {
  Category category;
  category.id = id;
  category.objects = 1;
  category.features.resize(schema.featureCount());
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    category.features[f].push_back(
        IntervalVector::point(values.subspan(schema.offset(f), schema.width(f))));
  }
  category.experiences.assign(action_count, Experience::None);
  category.contradictions.assign(action_count, 0);
  category.confirmations.assign(action_count, 0);
  category.doubted.assign(action_count, 0);
  category.estimates.assign(action_count, 0.0);
  category.rewarded.assign(action_count, 0);
  return category;
}

double Category::probability(std::size_t feature, std::size_t vector) const {
  return static_cast<double>(features.at(feature).at(vector).count) / static_cast<double>(objects);
}

std::optional<ActionId> Category::firstPositiveAction() const {
  for (ActionId a = 0; a < experiences.size(); ++a) {
    if (experiences[a] == Experience::Positive) return a;
  }
  return std::nullopt;
}

std::optional<ActionId> Category::bestPositiveAction() const {
  std::optional<ActionId> best;
  for (ActionId a = 0; a < experiences.size(); ++a) {
    if (experiences[a] != Experience::Positive) continue;
    if (!best || estimate(a) > estimate(*best)) best = a;
  }
  return best;
}

std::optional<std::size_t> findContainingVector(const std::vector<IntervalVector>& vectors,
                                                std::span<const double> values) {
  std::optional<std::size_t> best;
  double best_width = 0.0;
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    if (!vectors[i].contains(values)) continue;
    const double width = vectors[i].width();
    if (!best || width < best_width) {
      best = i;
      best_width = width;
    }
  }
  return best;
}

std::optional<double> fittingVectors(const Category& category,
                                     const Schema& schema,
                                     std::span<const double> values,
                                     std::span<std::uint32_t> vectors,
                                     bool any_combination) {
  const std::size_t feature_count = schema.featureCount();
  auto part = [&](std::size_t f) { return values.subspan(schema.offset(f), schema.width(f)); };
  double width = 0.0;
  if (category.joints.empty() || any_combination) {
    for (std::size_t f = 0; f < feature_count; ++f) {
      const auto v = findContainingVector(category.features[f], part(f));
      if (!v) return std::nullopt;
      vectors[f] = static_cast<std::uint32_t>(*v);
      width += category.features[f][*v].width();
    }
    return width;
  }
  const JointVector* best = nullptr;
  for (const JointVector& joint : category.joints) {
    bool contains = true;
    for (std::size_t f = 0; f < feature_count && contains; ++f) {
      contains = category.features[f][joint.vectors[f]].contains(part(f));
    }
    if (!contains) continue;  // most joints of most categories: their widths are not needed
    double joint_width = 0.0;
    for (std::size_t f = 0; f < feature_count; ++f) {
      joint_width += category.features[f][joint.vectors[f]].width();
    }
    if (best == nullptr || joint_width < width) {
      best = &joint;
      width = joint_width;
    }
  }
  if (best == nullptr) return std::nullopt;
  std::copy(best->vectors.begin(), best->vectors.end(), vectors.begin());
  return width;
}

bool fits(const Category& category, const Schema& schema, std::span<const double> values) {
  std::vector<std::uint32_t> vectors(schema.featureCount());
  return fittingVectors(category, schema, values, vectors).has_value();
}

}  // namespace hybridcat::knowledge
