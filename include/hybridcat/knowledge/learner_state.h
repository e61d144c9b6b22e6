#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/knowledge/category.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::knowledge {

/// Everything a learner knows between two learning steps, as plain values: what a store or an
/// export file holds. Learner::fromState() of a learner's state() continues exactly as the
/// learner would have (same decisions for the same inputs); similarities are recomputed from
/// the categories, not stored.
struct LearnerState {
  Schema schema;
  ActionSet actions;
  LearnerOptions options;
  std::vector<double> weights;       ///< one per feature, then experience
  std::uint64_t step = 0;            ///< objects perceived so far
  CategoryId next_id = 1;            ///< the id the next new category gets
  std::string rng;                   ///< the random engine's state, as std::mt19937_64 writes it
  std::vector<Category> categories;  ///< oldest first
  /// The log-likelihood of the rewards under each hypothesis about which features decide the
  /// action (weight_evidence = hypotheses), in the learner's order of hypotheses; empty when
  /// nothing has been scored since the last world change.
  std::vector<double> hypothesis_scores;
  /// The evidence, in log odds, that the world changed since the last change (surprise).
  double change_evidence = 0.0;
  /// World changes noticed so far (volatility = relearn counts them).
  std::uint64_t world_changes = 0;
  /// The log odds of a world whose rules keep changing against a stable one (volatile_hazard);
  /// above 0 the world is volatile.
  double volatility_evidence = 0.0;
  /// With lapses = doubt: the positive and negative rewards heard, and how many of those that
  /// were doubted the next reward showed to be lapses (their ratio is the lapse rate, D51).
  std::uint64_t rewards_heard = 0;
  std::uint64_t lapses_seen = 0;
  /// With repeated_surprise = once: the category whose surprise the change evidence last
  /// heard (kNoCategory while there is no evidence, or none was heard), D61.
  CategoryId last_surprised = kNoCategory;

  bool operator==(const LearnerState&) const = default;
};

/// `state` over a schema with characteristics added (Schema::positionsIn()): every interval
/// vector gets [0, 0] for each new characteristic, which is what its objects had of it, as
/// perception gave them no percentage for it. Equation 2's Delta is a sum of gaps, so every
/// similarity, and so every decision, stays what it was (docs/file_formats.md).
Result<LearnerState> widenState(const LearnerState& state, const Schema& wider);

/// An object's values over the wider schema: 0 for each new characteristic.
std::vector<double> widenValues(std::span<const double> values,
                                std::span<const std::size_t> positions,
                                std::size_t wider_count);

}  // namespace hybridcat::knowledge
