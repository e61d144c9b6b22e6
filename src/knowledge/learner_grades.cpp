// Graded rewards (docs/algorithm.md, D53): with reward_values = estimate an experience keeps,
// beside its sign, the mean of the rewards since the sign was set and their count, so that a
// category tells a good action from a better one and looks for the better one.

#include <algorithm>
#include <cmath>

#include "learner_impl.h"

namespace hybridcat::knowledge {

void Learner::Impl::clearExperiences(Category& category) {
  std::fill(category.experiences.begin(), category.experiences.end(), Experience::None);
  std::fill(category.estimates.begin(), category.estimates.end(), 0.0);
  std::fill(category.rewarded.begin(), category.rewarded.end(), 0u);
  // A doubt about an experience, or what a kind had been rewarded for before its failures
  // (D51, D64, D65), goes with the experience.
  std::fill(category.doubted.begin(), category.doubted.end(), std::uint8_t{0});
  for (JointVector& joint : category.joints) {
    joint.doubted.clear();
    joint.overturned.clear();
  }
}

void Learner::Impl::countRewardValue(std::size_t slot,
                                     ActionId action,
                                     double value,
                                     bool set_anew) {
  Category& category = slots[slot];
  // A doubted reward, or a neutral one against a kept sign, left the experience as it was:
  // the estimate stays the mean of the rewards that stand for it.
  if (category.experiences[action] != toExperience(signOf(value))) return;
  const auto leading_before = leadingExperiences(category, leading_a);
  const bool had_lesser = leading_before.data() != category.experiences.data();
  std::uint32_t& count = category.rewarded[action];
  double& mean = category.estimates[action];
  if (set_anew || count == 0) {
    mean = value;
    count = 1;
  } else {
    ++count;
    mean += (value - mean) / static_cast<double>(count);
  }
  // The category compares by other experiences now: its similarities are stale.
  const auto leading_after = leadingExperiences(category, leading_b);
  const bool has_lesser = leading_after.data() != category.experiences.data();
  if (had_lesser != has_lesser ||
      (had_lesser && !std::equal(leading_a.begin(), leading_a.end(), leading_b.begin()))) {
    recomputeRow(slot);
    markDirty(slot);
  }
}

void Learner::Impl::updateContent(std::size_t slot) {
  if (not_content.size() < slots.size()) not_content.resize(slots.size(), 0);
  const Category& category = slots[slot];
  bool any = false;
  for (ActionId a = 0; a < category.experiences.size(); ++a) {
    any |= category.experiences[a] == Experience::Positive && !contentWith(category, a);
  }
  not_content[slot] = any ? 1 : 0;
}

std::span<const Experience> Learner::Impl::leadingExperiences(
    const Category& category, std::vector<Experience>& scratch) const {
  const auto& experiences = category.experiences;
  if (options.reward_values != RewardValues::Estimate) return experiences;
  auto lesser = [&](ActionId a) {
    return experiences[a] == Experience::Positive && !contentWith(category, a);
  };
  bool any = false;
  for (ActionId a = 0; a < experiences.size(); ++a) any |= lesser(a);
  if (!any) return experiences;
  scratch.assign(experiences.begin(), experiences.end());
  for (ActionId a = 0; a < scratch.size(); ++a) {
    if (lesser(a)) scratch[a] = Experience::None;
  }
  return scratch;
}

void Learner::Impl::poolEstimates(Category& kept, const Category& gone, ActionId a) {
  const std::uint32_t total = kept.rewarded[a] + gone.rewarded[a];
  if (total == 0) return;
  kept.estimates[a] =
      (kept.estimates[a] * kept.rewarded[a] + gone.estimates[a] * gone.rewarded[a]) /
      static_cast<double>(total);
  kept.rewarded[a] = total;
}

bool Learner::Impl::differInDegree(const Category& a, const Category& b, ActionId action) const {
  if (options.reward_values != RewardValues::Estimate) return false;
  if (a.experiences[action] != Experience::Positive) return false;
  if (b.experiences[action] != Experience::Positive) return false;
  return std::abs(a.estimate(action) - b.estimate(action)) > options.better_margin;
}

bool Learner::Impl::seeksBetter(const Category& category, ActionId best) const {
  if (options.reward_values != RewardValues::Estimate) return false;
  // 1 is the best a reward can say: a supervisor who never gives it still has a best action.
  if (contentWith(category, best)) return false;
  return std::any_of(category.experiences.begin(), category.experiences.end(),
                     [](Experience e) { return e == Experience::None; });
}

bool Learner::Impl::tryBetterAction(std::size_t slot, Decision& decision) {
  const Category& category = slots[slot];
  auto untried = [&](ActionId a) { return category.experiences[a] == Experience::None; };
  // The most similar category that found an untried action good lends it, its best first.
  std::size_t lender = kNoSlot;
  ActionId lent = 0;
  double lender_similarity = 0.0;
  for (const std::size_t t : by_age) {
    if (t == slot) continue;
    const double similarity = combined(slot, t);
    if (!(similarity > 0.0) || (lender != kNoSlot && similarity <= lender_similarity)) continue;
    std::optional<ActionId> best;
    for (ActionId a = 0; a < actions.size(); ++a) {
      if (!untried(a) || slots[t].experiences[a] != Experience::Positive) continue;
      if (!contentWith(slots[t], a)) continue;
      if (!best || slots[t].estimate(a) > slots[t].estimate(*best)) best = a;
    }
    if (!best) continue;
    lender = t;
    lent = *best;
    lender_similarity = similarity;
  }
  if (lender != kNoSlot) {
    decision.action = lent;
    decision.rule = SelectionRule::Analogy;
    decision.analogy = slots[lender].id;
    decision.analogy_similarity = lender_similarity;
    return true;
  }
  bool found = false;
  decision.action = uniformAction(untried, found);
  decision.rule = SelectionRule::Untried;
  return found;
}

}  // namespace hybridcat::knowledge
