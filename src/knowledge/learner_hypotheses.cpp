// weight_evidence = hypotheses (docs/algorithm.md, D36): the feature weights as the belief
// over which features decide the action, each set of features scored by how well the
// categories alike in it predicted every reward.

#include <algorithm>
#include <cmath>

#include "learner_impl.h"

namespace hybridcat::knowledge {
namespace {

// Every set of features is a hypothesis while there are few features; beyond that the single
// features, every set lacking one, and all of them.
constexpr std::size_t kAllSubsetsUpTo = 6;

}  // namespace

void Learner::Impl::initHypotheses() {
  const std::size_t features = schema.featureCount();
  hypothesis_masks.clear();
  if (features <= kAllSubsetsUpTo) {
    for (std::uint64_t mask = 1; mask < (std::uint64_t{1} << features); ++mask) {
      hypothesis_masks.push_back(mask);
    }
  } else {
    for (std::size_t f = 0; f < features; ++f) {
      hypothesis_masks.push_back(std::uint64_t{1} << f);
      hypothesis_masks.push_back(~(std::uint64_t{1} << f));  // bits past the features unused
    }
    hypothesis_masks.push_back(~std::uint64_t{0});
  }
  hypothesis_members.assign(hypothesis_masks.size(), {});
  for (std::size_t h = 0; h < hypothesis_masks.size(); ++h) {
    for (std::size_t f = 0; f < features; ++f) {
      if ((hypothesis_masks[h] >> f) & 1U) hypothesis_members[h].push_back(f);
    }
  }
  hypothesis_scores.assign(hypothesis_masks.size(), 0.0);
}

void Learner::Impl::scoreHypotheses(std::size_t slot, ActionId action, Experience received) {
  if (received != Experience::Positive && received != Experience::Negative) return;
  const int outcome = received == Experience::Positive ? 1 : -1;
  const std::size_t count = hypothesis_masks.size();
  witness_agree.assign(count, 0.0);
  witness_total.assign(count, 0.0);
  // The object's own category is alike in every set of features.
  if (const int own = witnessOutcome(slot, action); own != 0) {
    const double say = static_cast<double>(slots[slot].objects - 1);
    for (std::size_t h = 0; h < count; ++h) {
      witness_total[h] += say;
      if (own == outcome) witness_agree[h] += say;
    }
  }
  for (const std::size_t t : by_age) {
    if (t == slot) continue;
    const int theirs = witnessOutcome(t, action);
    if (theirs == 0) continue;
    const auto values = pairValues(slot, t);
    const double objects = static_cast<double>(slots[t].objects);
    for (std::size_t h = 0; h < count; ++h) {
      double sum = 0.0;
      for (std::size_t f : hypothesis_members[h]) sum += values[f];
      const double mean = sum / static_cast<double>(hypothesis_members[h].size());
      const double say = objects * witnessKernel(mean);
      witness_total[h] += say;
      if (theirs == outcome) witness_agree[h] += say;
    }
  }
  for (std::size_t h = 0; h < count; ++h) {
    hypothesis_scores[h] += std::log(predictionOf(witness_agree[h], witness_total[h]));
  }
  // A feature's share of the feature weights is the belief that it is among those deciding.
  const double best = *std::max_element(hypothesis_scores.begin(), hypothesis_scores.end());
  feature_belief.assign(schema.featureCount(), 0.0);
  for (std::size_t h = 0; h < count; ++h) {
    const double belief = std::exp(hypothesis_scores[h] - best);
    for (std::size_t f : hypothesis_members[h]) feature_belief[f] += belief;
  }
  if (weights.shareFeatures(feature_belief)) weights_changed = true;
}

}  // namespace hybridcat::knowledge
