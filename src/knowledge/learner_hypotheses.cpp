// Hypotheses about which features decide the action, each set of features scored by how well
// the categories alike in it predicted every reward: with weight_evidence = hypotheses
// (docs/algorithm.md, D36) the feature weights are the belief over them; with change_attention
// = hypotheses (D46) the change evidence weighs the reward by their mixed prediction; with
// untried_ties = hypotheses (D48) rule 3 breaks its ties by it.

#include <algorithm>
#include <cmath>

#include "learner_impl.h"

namespace hybridcat::knowledge {
namespace {

// Every set of features is a hypothesis while there are few features; beyond that the single
// features, every set lacking one, and all of them.
constexpr std::size_t kAllSubsetsUpTo = 6;

}  // namespace

std::size_t Learner::Impl::hypothesisCount(std::size_t features) {
  return features <= kAllSubsetsUpTo ? (std::size_t{1} << features) - 1 : 2 * features + 1;
}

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
  single_hypothesis.assign(features, 0);
  for (std::size_t h = 0; h < hypothesis_masks.size(); ++h) {
    for (std::size_t f = 0; f < features; ++f) {
      if ((hypothesis_masks[h] >> f) & 1U) hypothesis_members[h].push_back(f);
    }
    if (hypothesis_members[h].size() == 1) single_hypothesis[hypothesis_members[h][0]] = h;
  }
  hypothesis_scores.assign(hypothesis_masks.size(), 0.0);
}

bool Learner::Impl::scoresHypotheses(const LearnerOptions& chosen) {
  // A volatile world changes weight_evidence only from paper-cases (updatePlasticity()).
  return chosen.weight_evidence == WeightEvidence::Hypotheses ||
         (chosen.world_change == WorldChange::ForgetAll &&
          chosen.change_detection == ChangeDetection::Surprise &&
          chosen.change_attention == ChangeAttention::Hypotheses) ||
         (chosen.untried_choice == UntriedChoice::LeastFailed &&
          chosen.untried_ties == UntriedTies::Hypotheses);
}

void Learner::Impl::witnessHypotheses(std::size_t slot, ActionId action, int outcome) {
  const std::size_t count = hypothesis_masks.size();
  witness_agree.assign(count, 0.0);
  witness_total.assign(count, 0.0);
  witnessed_prior = witnessPrior(outcome);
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
    // Each hypothesis's kernel of the pair is kept with its similarities (computePair()).
    const auto kernels = pairKernels(slot, t);
    const double objects = static_cast<double>(slots[t].objects);
    for (std::size_t h = 0; h < count; ++h) {
      const double say = objects * kernels[h];
      witness_total[h] += say;
      if (theirs == outcome) witness_agree[h] += say;
    }
  }
}

double Learner::Impl::hypothesesPrediction() const {
  // The posterior predictive: each set's prediction, weighed by its likelihood of the rewards
  // so far (the prior over the sets uniform).
  const double best = *std::max_element(hypothesis_scores.begin(), hypothesis_scores.end());
  double mixture = 0.0, belief = 0.0;
  for (std::size_t h = 0; h < hypothesis_scores.size(); ++h) {
    const double posterior = std::exp(hypothesis_scores[h] - best);
    mixture += posterior * predictionOf(witness_agree[h], witness_total[h], witnessed_prior);
    belief += posterior;
  }
  return mixture / belief;
}

double Learner::Impl::hypothesesPositive(std::size_t slot, ActionId action) {
  witnessHypotheses(slot, action, 1);
  return hypothesesPrediction();
}

void Learner::Impl::scoreHypotheses() {
  for (std::size_t h = 0; h < hypothesis_scores.size(); ++h) {
    hypothesis_scores[h] +=
        std::log(predictionOf(witness_agree[h], witness_total[h], witnessed_prior));
  }
  if (plasticity.weight_evidence != WeightEvidence::Hypotheses) return;
  // A feature's share of the feature weights is the belief that it is among those deciding.
  const double best = *std::max_element(hypothesis_scores.begin(), hypothesis_scores.end());
  feature_belief.assign(schema.featureCount(), 0.0);
  for (std::size_t h = 0; h < hypothesis_scores.size(); ++h) {
    const double belief = std::exp(hypothesis_scores[h] - best);
    for (std::size_t f : hypothesis_members[h]) feature_belief[f] += belief;
  }
  if (weights.shareFeatures(feature_belief)) weights_changed = true;
}

}  // namespace hybridcat::knowledge
