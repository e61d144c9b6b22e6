#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/interval.h"

namespace hybridcat::knowledge {

/// Identifies a category for the life of a learner. Ids are never reused; 0 means none.
using CategoryId = std::uint64_t;
inline constexpr CategoryId kNoCategory = 0;

/// An object category of the knowledge graph (paper: Knowledge Representation): per feature a
/// set of interval vectors with occurrence counts, the number of objects it holds, and per
/// action the experience made with it.
struct Category {
  CategoryId id = kNoCategory;
  /// features[f] are the interval vectors of feature f; each vector's count says how many of
  /// the category's objects were counted in it, so the counts of every feature sum to objects.
  std::vector<std::vector<IntervalVector>> features;
  std::int64_t objects = 0;
  /// experiences[a] is what the category has experienced with action a.
  std::vector<Experience> experiences;
  /// contradictions[a] counts the rewards with action a that contradicted experiences[a]
  /// since it was last confirmed (Contradiction::OverwriteRepeated); 0 for the paper's readings.
  std::vector<std::uint32_t> contradictions;

  /// A category holding one object, with no experience yet.
  static Category fromObject(CategoryId id,
                             const Schema& schema,
                             std::size_t action_count,
                             std::span<const double> values);

  /// Occurrence probability P(c) of interval vector `vector` of feature `feature`:
  /// its count over the objects in the category.
  double probability(std::size_t feature, std::size_t vector) const;

  /// The first action with a positive experience, if any.
  std::optional<ActionId> firstPositiveAction() const;

  bool operator==(const Category&) const = default;
};

/// Index of the most specific (narrowest) interval vector of `vectors` containing `values`,
/// the earliest on a tie; nullopt when none contains them.
std::optional<std::size_t> findContainingVector(const std::vector<IntervalVector>& vectors,
                                                std::span<const double> values);

/// The paper's fit test: an object fits a category when, for every feature, one of the
/// category's interval vectors contains all of the object's values of that feature.
bool fits(const Category& category, const Schema& schema, std::span<const double> values);

}  // namespace hybridcat::knowledge
