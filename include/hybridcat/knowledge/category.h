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

/// A combination of interval vectors that objects of a category showed together: per feature
/// the index of its vector in Category::features, and how many of the objects showed it.
struct JointVector {
  std::vector<std::uint32_t> vectors;
  std::int64_t count = 0;
  /// With lapses = doubt: per action, how many rewards of the combination's objects agreed
  /// with the category's experience (empty until one did). A reward against an experience is
  /// doubted only where the object's own combination confirmed it, so that an object unlike
  /// those that did is split off at once, as the paper does.
  std::vector<std::uint32_t> agreed;
  /// With doubt_settled_by = same-kind (docs/algorithm.md, D64): per action, 1 where the
  /// reward the category doubts (Category::doubted) was for an object of this combination
  /// (empty until one was), so that only this kind's next reward settles it.
  std::vector<std::uint8_t> doubted{};
  /// With failed_retry = record (docs/algorithm.md, D65): per action, 1 where this
  /// combination's objects had been rewarded for the positive experience that the category's
  /// present negative one overturned (empty while there is none).
  std::vector<std::uint8_t> overturned{};

  bool operator==(const JointVector&) const = default;
};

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
  /// With lapses = doubt (docs/algorithm.md, D51): confirmations[a] counts the rewards that
  /// agreed with experiences[a] since it was set, the one that set it included; doubted[a] is
  /// 1 while a reward against it is held as a possible lapse. All 0 with lapses = believe.
  std::vector<std::uint32_t> confirmations;
  std::vector<std::uint8_t> doubted;
  /// With fit_test = joint or joint-first (docs/algorithm.md, D45) the combinations of vectors
  /// its objects showed, whose counts sum to objects; an object then fits only one of them (or,
  /// with joint-first, any where no category holds its combination). Empty for the paper's
  /// reading, where any vector of each feature may go with any of the others.
  std::vector<JointVector> joints;
  /// With decay = unseen (docs/algorithm.md, D52): the steps of the first and of the latest
  /// object counted in the category (after a merge, of either category). 0 with decay = off.
  std::uint64_t first_seen = 0;
  std::uint64_t last_seen = 0;
  /// With reward_values = estimate (docs/algorithm.md, D53): estimates[a] is the mean of the
  /// rewards with action a since experiences[a] was set (of its sign), rewarded[a] their count.
  /// A count of 0 (the paper's reading, knowledge written before D53) means the sign's value.
  std::vector<double> estimates;
  std::vector<std::uint32_t> rewarded;

  /// A category holding one object, with no experience yet (and no joints).
  static Category fromObject(CategoryId id,
                             const Schema& schema,
                             std::size_t action_count,
                             std::span<const double> values);

  /// Occurrence probability P(c) of interval vector `vector` of feature `feature`:
  /// its count over the objects in the category.
  double probability(std::size_t feature, std::size_t vector) const;

  /// The first action with a positive experience, if any.
  std::optional<ActionId> firstPositiveAction() const;
  /// What the category expects of action a: its estimate where rewards were counted, else its
  /// experience's value (1 positive, -1 negative, 0 neutral or none). Inline: the votes of
  /// rule 2 read it for every category.
  double estimate(ActionId a) const {
    if (a < rewarded.size() && rewarded[a] > 0) return estimates[a];
    if (experiences[a] == Experience::Positive) return 1.0;
    return experiences[a] == Experience::Negative ? -1.0 : 0.0;
  }
  /// The positive action with the highest estimate, the first on a tie (so firstPositiveAction()
  /// where every reward was +1 or -1), if any.
  std::optional<ActionId> bestPositiveAction() const;

  bool operator==(const Category&) const = default;
};

/// Index of the most specific (narrowest) interval vector of `vectors` containing `values`,
/// the earliest on a tie; nullopt when none contains them.
std::optional<std::size_t> findContainingVector(const std::vector<IntervalVector>& vectors,
                                                std::span<const double> values);

/// Whether the object fits the category, and which of its vectors it fits: one index per
/// feature into `vectors` (of the schema's feature count), and the sum of their widths returned.
/// The paper's test: for every feature, one of the category's interval vectors contains all of
/// the object's values of that feature (the narrowest, the earliest on a tie). A category with
/// joints admits only their combinations: the joint whose vectors contain the object, the
/// narrowest in all. `any_combination` applies the paper's test to a category with joints too.
std::optional<double> fittingVectors(const Category& category,
                                     const Schema& schema,
                                     std::span<const double> values,
                                     std::span<std::uint32_t> vectors,
                                     bool any_combination = false);

/// Whether the object fits the category (fittingVectors finds vectors for it).
bool fits(const Category& category, const Schema& schema, std::span<const double> values);

}  // namespace hybridcat::knowledge
