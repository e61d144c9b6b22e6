#include "hybridcat/knowledge/category.h"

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

bool fits(const Category& category, const Schema& schema, std::span<const double> values) {
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    if (!findContainingVector(category.features[f],
                              values.subspan(schema.offset(f), schema.width(f)))) {
      return false;
    }
  }
  return true;
}

}  // namespace hybridcat::knowledge
