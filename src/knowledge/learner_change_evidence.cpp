// change_detection = surprise (docs/algorithm.md, D37, D46): the evidence that the world
// changed, from how confidently the categories alike to an object predicted its reward wrongly.

#include <algorithm>
#include <cmath>

#include "learner_impl.h"

namespace hybridcat::knowledge {
namespace {

// How sharply a witness's say falls with its unlikeness to the object: alike in every feature
// it counts in full, at a similarity of 0.8 it counts 0.14 (the scale of analogy_tau's
// default).
constexpr double kWitnessTau = 0.1;

}  // namespace

double Learner::Impl::witnessKernel(double similarity) {
  return std::exp((similarity - 1.0) / kWitnessTau);
}

double Learner::Impl::predictionOf(double agree, double total, double prior) {
  return (agree + prior) / (total + 1.0);
}

double Learner::Impl::witnessPrior(int outcome) const {
  // One count, shared between the outcomes: with no witness, the reward is as likely as
  // witness_prior says, and with `alternative` as likely as in a changed world (D49).
  return options.witness_prior == WitnessPrior::Alternative ? changedWorldChance(outcome) : 0.5;
}

double Learner::Impl::changedWorldChance(int outcome) const {
  // Either as likely, or, as the witnesses read experiences (witnessOutcome()), positive for
  // one action of all, any as likely (D47). A single action is right in any world; a
  // negative reward of it is then as unforeseen as in the even reading.
  if (options.change_alternative != ChangeAlternative::OneRightAction || actions.size() < 2) {
    return 0.5;
  }
  const double positive = 1.0 / static_cast<double>(actions.size());
  return outcome > 0 ? positive : 1.0 - positive;
}

int Learner::Impl::witnessOutcome(std::size_t t, ActionId action) const {
  const auto& experiences = slots[t].experiences;
  if (experiences[action] == Experience::Positive) return 1;
  if (experiences[action] == Experience::Negative) return -1;
  // A category that found another action right would have found this one wrong: one action is
  // right for what a category holds (as distinct_positives = disagreement reads it).
  for (ActionId a = 0; a < experiences.size(); ++a) {
    if (a != action && experiences[a] == Experience::Positive) return -1;
  }
  return 0;
}

bool Learner::Impl::detectsChange(std::size_t slot, ActionId action, Experience received) {
  if (options.world_change != WorldChange::ForgetAll ||
      options.change_detection != ChangeDetection::Surprise) {
    return false;
  }
  if (received != Experience::Positive && received != Experience::Negative) return false;
  const int outcome = received == Experience::Positive ? 1 : -1;
  if (options.change_attention == ChangeAttention::Hypotheses) {
    // Each set of features predicts through the categories alike in it (witnessHypotheses()).
    return believesChange(hypothesesPrediction(), outcome, slots[slot].id);
  }
  // Every category with something to say about the action predicts the reward, saying as much
  // as it holds objects and as it is alike to the object in the learner's weighted features;
  // the object's own category is alike in everything and holds the object besides.
  double agree = 0.0, total = 0.0;
  if (const int own = witnessOutcome(slot, action); own != 0) {
    const double say = static_cast<double>(slots[slot].objects - 1);
    total += say;
    if (own == outcome) agree += say;
  }
  for (const std::size_t t : by_age) {
    if (t == slot) continue;
    const int theirs = witnessOutcome(t, action);
    if (theirs == 0) continue;
    const double say =
        static_cast<double>(slots[t].objects) * witnessKernel(featureOnlySimilarity(slot, t));
    total += say;
    if (theirs == outcome) agree += say;
  }
  return believesChange(predictionOf(agree, total, witnessPrior(outcome)), outcome, slots[slot].id);
}

bool Learner::Impl::believesChange(double prediction, int outcome, CategoryId surprised) {
  // Had the world changed, the witnesses' experiences would say nothing (D37), and the reward
  // would be as changedWorldChance() says. The cumulative sum of the log likelihood ratio,
  // restarted where it falls below 0, is the evidence that it changed since.
  // With a single action every reward is positive in any world: it tells none apart.
  if (options.change_alternative == ChangeAlternative::OneRightAction && actions.size() < 2) {
    return false;
  }
  if (options.lapses == Lapses::Doubt) {
    // A supervisor who errs at the lapse rate seen so far gives any reward with at least that
    // chance, however sure the witnesses are.
    const double lapse = lapseRate();
    prediction = (1.0 - lapse) * prediction + lapse * (1.0 - prediction);
  }
  const double changed = changedWorldChance(outcome);
  double surprise = std::log(changed / prediction);
  if (surprise > 0.0 && options.repeated_surprise == RepeatedSurprise::Once && lapses_seen > 0) {
    // From a supervisor seen to lapse, one category surprised again and again is that
    // category's bad luck (or its own rule's change, which it relearns alone, D55); a change of
    // the world surprises several categories (D61). Before any lapse every surprise counts.
    if (surprised == last_surprised) surprise = 0.0;
    last_surprised = surprised;
  }
  change_evidence = std::max(0.0, change_evidence + surprise);
  if (change_evidence == 0.0) last_surprised = kNoCategory;
  const double hazard = options.change_hazard;
  return change_evidence > std::log((1.0 - hazard) / hazard);
}

}  // namespace hybridcat::knowledge
