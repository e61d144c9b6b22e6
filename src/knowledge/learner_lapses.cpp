// lapses = doubt (docs/algorithm.md, D51): a supervisor who now and then gives the wrong
// reward. A reward against an experience the object's own kind confirmed is held until the
// next reward of that category and action tells a lapse from a change.

#include <algorithm>
#include <cmath>
#include <limits>

#include "learner_impl.h"

namespace hybridcat::knowledge {

double Learner::Impl::lapseRate() const {
  return static_cast<double>(lapses_seen) / (static_cast<double>(rewards_heard) + 1.0);
}

JointVector* Learner::Impl::objectJoint(std::size_t slot) {
  for (JointVector& joint : slots[slot].joints) {
    if (std::equal(joint.vectors.begin(), joint.vectors.end(), pending_vectors.begin())) {
      return &joint;
    }
  }
  return nullptr;
}

bool Learner::Impl::takesDoubtOver(std::size_t slot, ActionId action) {
  if (options.doubt_settled_by != DoubtSettledBy::SameKind || lapses_seen == 0) return false;
  const Category& category = slots[slot];
  const auto doubted_kind = std::find_if(
      category.joints.begin(), category.joints.end(), [action](const JointVector& joint) {
        return action < joint.doubted.size() && joint.doubted[action] != 0;
      });
  if (doubted_kind == category.joints.end()) return false;  // its kind is not known
  const JointVector* joint = objectJoint(slot);
  return joint != nullptr && joint != &*doubted_kind && action < joint->agreed.size() &&
         joint->agreed[action] > 0;
}

namespace {

// Sets `list[action]` to 0; a list of nothing but zeros is held as none, as one read from a
// file that names none.
template <typename Count>
void clearEntry(std::vector<Count>& list, ActionId action) {
  if (action >= list.size()) return;
  list[action] = 0;
  if (std::all_of(list.begin(), list.end(), [](Count c) { return c == 0; })) list.clear();
}

}  // namespace

void Learner::Impl::dropDoubt(JointVector& joint, ActionId action) {
  clearEntry(joint.doubted, action);
}

void Learner::Impl::dropOverturned(JointVector& joint, ActionId action) {
  clearEntry(joint.overturned, action);
}

void Learner::Impl::recordOverturn(std::size_t slot, ActionId action) {
  if (options.failed_retry != FailedRetry::Record) return;
  if (slots[slot].experiences[action] != Experience::Negative) return;
  if (JointVector* kind = objectJoint(slot)) {
    kind->overturned.resize(actions.size(), 0);
    kind->overturned[action] = 1;
  }
}

void Learner::Impl::holdDoubt(std::size_t slot, ActionId action) {
  Category& category = slots[slot];
  category.doubted[action] = 1;
  if (options.doubt_settled_by != DoubtSettledBy::SameKind) return;
  JointVector* kind = objectJoint(slot);
  for (JointVector& joint : category.joints) {
    if (&joint == kind) {
      joint.doubted.resize(actions.size(), 0);
      joint.doubted[action] = 1;
    } else {
      dropDoubt(joint, action);
    }
  }
}

void Learner::Impl::settleDoubt(Category& category, ActionId action) {
  category.doubted[action] = 0;
  for (JointVector& joint : category.joints) dropDoubt(joint, action);
}

bool Learner::Impl::doubtsReward(std::size_t slot, ActionId action, Experience received) {
  Category& category = slots[slot];
  const Experience stored = category.experiences[action];
  doubt_taken_over = false;
  if (category.doubted[action] != 0) {
    // Another kind's contradiction says nothing of the doubted kind's reward: two slips in a
    // row on two kinds are as likely as their category's rule changing, and the next reward
    // of each kind tells them apart (D64).
    if (contradicts(stored, received) && takesDoubtOver(slot, action)) {
      doubt_taken_over = true;
      return true;
    }
    // The reward after a doubted one decides: the same as the experience, the doubted one was a
    // lapse; against it as well, this one counts as any contradiction does.
    settleDoubt(category, action);
    if (received == stored) ++lapses_seen;
    return false;
  }
  if (!contradicts(stored, received) || category.confirmations[action] < 2) return false;
  // Objects of another kind than those that confirmed the experience may simply not belong:
  // the paper's split is the answer to those. Without joints the object's kind is known only
  // when the category holds nothing else.
  if (category.joints.empty()) return holdsOnlyPending(slot);
  const JointVector* joint = objectJoint(slot);
  return joint != nullptr && action < joint->agreed.size() && joint->agreed[action] > 0;
}

void Learner::Impl::recordAgreement(std::size_t slot,
                                    ActionId action,
                                    Experience received,
                                    const RewardSummary& summary) {
  Category& category = slots[slot];
  if (category.experiences[action] != received) return;
  if (summary.experience_changed || summary.split) {
    // A new experience: what agreed with the old one says nothing about it.
    category.confirmations[action] = 1;
    for (JointVector& joint : category.joints) {
      if (action < joint.agreed.size()) joint.agreed[action] = 0;
      dropOverturned(joint, action);
    }
    return;
  }
  ++category.confirmations[action];
  // A category confirmed often enough may now merge below theta_mc (D54): its pairs are
  // checked again.
  if (options.merge_confirmations > 0.0 && static_cast<double>(category.confirmations[action]) ==
                                               std::ceil(options.merge_confirmations)) {
    markDirty(slot);
  }
  if (JointVector* joint = objectJoint(slot)) {
    joint->agreed.resize(actions.size(), 0);
    ++joint->agreed[action];
  }
}

void Learner::Impl::forgetAgreement(Category& category) {
  std::fill(category.confirmations.begin(), category.confirmations.end(), 0u);
  std::fill(category.doubted.begin(), category.doubted.end(), std::uint8_t{0});
  for (JointVector& joint : category.joints) {
    joint.agreed.clear();
    joint.doubted.clear();
    joint.overturned.clear();
  }
}

ActionId Learner::Impl::leastFailedAction(std::size_t slot, bool& found) {
  // Every action failed: the one whose failure was confirmed least often is the likeliest to
  // have failed by a lapse.
  const auto& confirmed = slots[slot].confirmations;
  const std::uint32_t least = *std::min_element(confirmed.begin(), confirmed.end());
  auto least_failed = [&](ActionId a) { return confirmed[a] == least; };
  if (options.failed_ties == FailedTies::Hypotheses && scoresHypotheses(options)) {
    // Of failures confirmed equally often (a slip on the right action's first reward leaves it
    // failed as often as the wrong ones), the one that the categories alike to the object in
    // some set of features say is right (D56), as among untried actions (D48).
    tie_predictions.assign(actions.size(), 0.0);
    double top = 0.0;
    for (ActionId a = 0; a < actions.size(); ++a) {
      if (!least_failed(a)) continue;
      tie_predictions[a] = hypothesesPositive(slot, a);
      top = std::max(top, tie_predictions[a]);
    }
    return uniformAction([&](ActionId a) { return least_failed(a) && tie_predictions[a] == top; },
                         found);
  }
  return uniformAction(least_failed, found);
}

bool Learner::Impl::retriesFailed(std::size_t slot, Decision& decision) {
  if (options.failed_retry == FailedRetry::Last || lapses_seen == 0 || !scoresHypotheses(options)) {
    return false;
  }
  // One action is right. Its chance before this category's own rewards is what the categories
  // alike to the object predict (D48); each failure it was given since is a lapse, at the rate
  // seen, where each failure of a wrong action is a reward given as meant. So, against an
  // untried action, a failed one is likelier right by prediction x (lapse / (1 - lapse)) per
  // failure.
  const double lapse = lapseRate();
  const double per_failure = std::log(lapse / (1.0 - lapse));
  const Category& category = slots[slot];
  // With record, a reward that had confirmed the action for this kind before it failed weighs
  // a failure up: right, it was a reward given as meant, wrong, a lapse (D65).
  const JointVector* kind =
      options.failed_retry == FailedRetry::Record ? objectJoint(slot) : nullptr;
  double best_failed = -std::numeric_limits<double>::infinity();
  double best_untried = best_failed;
  ActionId retried = 0;
  for (ActionId a = 0; a < actions.size(); ++a) {
    const Experience experience = category.experiences[a];
    if (experience == Experience::Positive) continue;
    double score = std::log(hypothesesPositive(slot, a));
    if (experience == Experience::Negative) {
      double failures = std::max(1.0, static_cast<double>(category.confirmations[a]));
      if (kind != nullptr && a < kind->overturned.size()) {
        failures -= static_cast<double>(kind->overturned[a]);
      }
      score += failures * per_failure;
      if (score > best_failed) {
        best_failed = score;
        retried = a;
      }
    } else {
      best_untried = std::max(best_untried, score);
    }
  }
  if (!(best_failed > best_untried)) return false;
  decision.action = retried;
  decision.rule = SelectionRule::RetryFailed;
  return true;
}

}  // namespace hybridcat::knowledge
