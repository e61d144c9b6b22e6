#include "hybridcat/knowledge/learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hybridcat/knowledge/similarity.h"
#include "learner_impl.h"

namespace hybridcat::knowledge {

Learner::Impl::Impl(Schema schema_in,
                    ActionSet actions_in,
                    LearnerOptions options_in,
                    std::uint64_t seed)
    : schema(std::move(schema_in)),
      actions(std::move(actions_in)),
      options(options_in),
      rng(seed),
      weights(schema.featureCount()),
      cached_kernels(scoresHypotheses(options) ? hypothesisCount(schema.featureCount()) : 0),
      cache(schema.featureCount() + 1, cached_kernels, kSimilarityCacheBytes),
      pending_vectors(schema.featureCount(), 0),
      fit_vectors(schema.featureCount(), 0),
      pending_values(schema.valueCount(), 0.0) {
  slot_of_id.push_back(kNoSlot);  // id 0 is kNoCategory
  events.reserve(64);
  initHypotheses();
  updatePlasticity();
  // The learner's two readings of its supervisor: one who changes the rules at an object with
  // probability change_hazard, one who does with volatile_hazard (D50). Every object that
  // passes without a noticed change favours the first, every noticed change the second.
  const double stable = options.change_hazard, changing = options.volatile_hazard;
  weighs_volatility = options.volatility == Volatility::Relearn && changing > stable;
  if (weighs_volatility) {
    volatility_per_object = std::log((1.0 - changing) / (1.0 - stable));
    volatility_per_change = std::log(changing / stable);
  }
}

void Learner::Impl::updatePlasticity() {
  plasticity = {options.theta_mc, options.delta_aw, options.theta_wc, options.weight_evidence};
  const bool volatile_world =
      options.volatility == Volatility::Relearn &&
      (static_cast<double>(world_changes) >= options.volatile_after || volatility_evidence > 0.0);
  if (!volatile_world) return;
  // relearning()'s values; a learner already more plastic keeps its own.
  const LearnerOptions relearning = LearnerOptions::relearning();
  plasticity.theta_mc = relearning.theta_mc;
  plasticity.delta_aw = std::max(options.delta_aw, relearning.delta_aw);
  plasticity.theta_wc = std::min(options.theta_wc, relearning.theta_wc);
  if (options.weight_evidence == WeightEvidence::PaperCases) {
    plasticity.weight_evidence = relearning.weight_evidence;
  }
}

void Learner::Impl::weighVolatility(bool changed) {
  // Once the changes have shown a volatile world, it stays one, as after volatile_after.
  if (!weighs_volatility || volatility_evidence > 0.0) return;
  volatility_evidence += changed ? volatility_per_change : volatility_per_object;
}

std::size_t Learner::Impl::slotOf(CategoryId id) const {
  if (id >= slot_of_id.size() || slot_of_id[id] == kNoSlot) {
    throw std::out_of_range("no category with id " + std::to_string(id));
  }
  return slot_of_id[id];
}

double Learner::Impl::combined(std::size_t s, std::size_t t) const {
  if (s == t) return 1.0;
  const auto values = pairValues(s, t);
  double sum = 0.0;
  for (std::size_t a = 0; a < values.size(); ++a) sum += weights[a] * values[a];
  return sum / weights.total();
}

void Learner::Impl::emit(const Event& event) {
  events.push_back(event);
  if (listener) listener(event);
}

void Learner::Impl::markDirty(std::size_t slot) {
  if (!is_dirty[slot]) {
    is_dirty[slot] = 1;
    dirty.push_back(slot);
  }
}

std::size_t Learner::Impl::findFittingSlot(std::span<const double> values) const {
  const std::size_t jointly = findFittingSlot(values, false);
  if (jointly != kNoSlot || options.fit_test != FitTest::JointFirst) return jointly;
  return findFittingSlot(values, true);
}

std::size_t Learner::Impl::findFittingSlot(std::span<const double> values,
                                           bool any_combination) const {
  std::size_t best = kNoSlot;
  double best_width = 0.0;
  for (std::size_t s = 0; s < slots.size(); ++s) {
    if (!alive[s] || outsideFitBox(s, values)) continue;
    const Category& category = slots[s];
    const auto fit = fittingVectors(category, schema, values, fit_vectors, any_combination);
    if (!fit) continue;
    const double width = *fit;
    bool better = best == kNoSlot;
    if (!better) {
      const Category& incumbent = slots[best];
      switch (options.fit_tie) {
        case FitTieRule::MostSpecific:
          better = width < best_width || (width == best_width && category.id < incumbent.id);
          break;
        case FitTieRule::MostObjects:
          better = category.objects > incumbent.objects ||
                   (category.objects == incumbent.objects && category.id < incumbent.id);
          break;
        case FitTieRule::Newest:
          better = category.id > incumbent.id;
          break;
      }
    }
    if (better) {
      best = s;
      best_width = width;
    }
  }
  return best;
}

void Learner::Impl::updateFitBox(std::size_t slot) {
  const std::size_t width = schema.valueCount();
  const std::size_t features = schema.featureCount();
  if (fit_boxes.size() < slots.size() * 2 * width) {
    fit_boxes.resize(slots.size() * 2 * width);
    single_vector.resize(slots.size() * features);
  }
  double* lower = fit_boxes.data() + slot * 2 * width;
  double* upper = lower + width;
  const Category& category = slots[slot];
  for (std::size_t f = 0; f < features; ++f) {
    // As featureSimilarity() takes its shortcut: one vector that holds every object.
    const auto& vectors = category.features[f];
    single_vector[slot * features + f] =
        vectors.size() == 1 && vectors[0].count == category.objects;
    const std::size_t offset = schema.offset(f);
    for (std::size_t c = 0; c < schema.width(f); ++c) {
      double low = std::numeric_limits<double>::infinity();
      double high = -std::numeric_limits<double>::infinity();
      for (const IntervalVector& vector : category.features[f]) {
        low = std::min(low, vector.bounds[c].lower);
        high = std::max(high, vector.bounds[c].upper);
      }
      lower[offset + c] = low;
      upper[offset + c] = high;
    }
  }
}

bool Learner::Impl::outsideFitBox(std::size_t slot, std::span<const double> values) const {
  const std::size_t width = values.size();
  const double* lower = fit_boxes.data() + slot * 2 * width;
  const double* upper = lower + width;
  for (std::size_t i = 0; i < width; ++i) {
    if (values[i] < lower[i] || values[i] > upper[i]) return true;
  }
  return false;
}

void Learner::Impl::countObject(std::size_t slot, std::span<const double> values) {
  Category& category = slots[slot];
  // With one interval vector per feature every P(c) stays 1, so no similarity changes and the
  // row need not be recomputed.
  bool probabilities_change = false;
  for (const auto& vectors : category.features) probabilities_change |= vectors.size() > 1;
  if (!fittingVectors(category, schema, values, fit_vectors)) {
    // joint-first found no category that admits the object jointly: it shows the category a
    // new combination.
    fittingVectors(category, schema, values, fit_vectors, true);
    category.joints.push_back({fit_vectors, 0, {}});
  }
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    ++category.features[f][fit_vectors[f]].count;
    pending_vectors[f] = fit_vectors[f];
  }
  for (JointVector& joint : category.joints) {
    if (joint.vectors == fit_vectors) ++joint.count;
  }
  ++category.objects;
  noteSeen(category);
  if (probabilities_change) {
    recomputeRow(slot);
    markDirty(slot);
  }
}

Category Learner::Impl::categoryOf(CategoryId id, std::span<const double> values) const {
  Category category = Category::fromObject(id, schema, actions.size(), values);
  if (options.fit_test != FitTest::PerFeature) {
    category.joints.push_back({std::vector<std::uint32_t>(schema.featureCount(), 0), 1, {}});
  }
  noteSeen(category);
  return category;
}

std::size_t Learner::Impl::createCategory(std::span<const double> values) {
  const CategoryId id = next_id++;
  std::size_t slot = 0;
  if (!free_slots.empty()) {
    slot = free_slots.back();
    free_slots.pop_back();
  } else {
    slot = slots.size();
    slots.emplace_back();
    alive.push_back(0);
    is_dirty.push_back(0);
    cache.reserve(slots.size());
  }
  slots[slot] = categoryOf(id, values);
  alive[slot] = 1;
  slot_of_id.push_back(slot);
  by_age.push_back(slot);  // the newest id
  std::fill(pending_vectors.begin(), pending_vectors.end(), 0);
  recomputeRow(slot);
  markDirty(slot);
  return slot;
}

void Learner::Impl::removeSlot(std::size_t slot) {
  cache.drop(slot);
  slot_of_id[slots[slot].id] = kNoSlot;
  alive[slot] = 0;
  free_slots.push_back(slot);
  by_age.erase(std::find(by_age.begin(), by_age.end(), slot));
}

void Learner::Impl::computePair(std::size_t s, std::size_t t, double* out, double* kernels) const {
  const Category& a = slots[s];
  const Category& b = slots[t];
  const std::size_t features = schema.featureCount();
  const std::size_t width = schema.valueCount();
  const bool boxes_suffice = options.feature_similarity != FeatureSimilarity::Expected;
  for (std::size_t f = 0; f < features; ++f) {
    if (boxes_suffice && single_vector[s * features + f] && single_vector[t * features + f]) {
      // 1 - Delta of the two vectors, summed in featureSimilarity()'s order, so the value is
      // the same to the last bit, from memory the fit test reads anyway.
      const double* lower_a = fit_boxes.data() + s * 2 * width;
      const double* lower_b = fit_boxes.data() + t * 2 * width;
      double distance = 0.0;
      for (std::size_t c = schema.offset(f), end = c + schema.width(f); c < end; ++c) {
        const Interval x{lower_a[c], lower_a[width + c]}, y{lower_b[c], lower_b[width + c]};
        distance += x.gap(y);
      }
      out[f] = 1.0 - distance;
      continue;
    }
    out[f] = featureSimilarity(a.features[f], a.objects, b.features[f], b.objects,
                               options.feature_similarity);
  }
  const std::span<const Experience> ea = not_content[s]
                                             ? leadingExperiences(a, leading_a)
                                             : std::span<const Experience>(a.experiences);
  const std::span<const Experience> eb = not_content[t]
                                             ? leadingExperiences(b, leading_b)
                                             : std::span<const Experience>(b.experiences);
  out[schema.featureCount()] =
      experienceSimilarity(ea, eb, options.shared_negative, options.distinct_positives);
  // Each hypothesis's witness kernel of its mean similarity. The kernel of a mean is the
  // geometric mean of the kernels, so a set of two features needs no exponential of its own:
  // its features' sets come before it (initHypotheses()).
  for (std::size_t h = 0; h < cached_kernels; ++h) {
    const auto& members = hypothesis_members[h];
    if (members.size() == 1) {
      kernels[h] = witnessKernel(out[members[0]]);
    } else if (members.size() == 2) {
      kernels[h] = std::sqrt(kernels[single_hypothesis[members[0]]] *
                             kernels[single_hypothesis[members[1]]]);
    } else {
      double sum = 0.0;
      for (std::size_t f : members) sum += out[f];
      kernels[h] = witnessKernel(sum / static_cast<double>(members.size()));
    }
  }
}

double* Learner::Impl::cachedRow(std::size_t s) const {
  double* row = cache.find(s);
  if (row == nullptr) {
    row = cache.claim(s);
    fillRow(s, row);
  }
  return row;
}

std::span<const double> Learner::Impl::pairValues(std::size_t s, std::size_t t) const {
  return {cache.values(cachedRow(s), t), schema.featureCount() + 1};
}

std::span<const double> Learner::Impl::pairKernels(std::size_t s, std::size_t t) const {
  return {cache.derived(cachedRow(s), t), cached_kernels};
}

void Learner::Impl::fillRow(std::size_t s, double* row) const {
  for (std::size_t u = 0; u < slots.size(); ++u) {
    if (alive[u] && u != s) computePair(s, u, cache.values(row, u), cache.derived(row, u));
  }
}

void Learner::Impl::recomputeRow(std::size_t slot) {
  updateFitBox(slot);
  updateContent(slot);
  // Both measures are symmetric to the last bit, so each row holds what the other's would.
  double* own = cache.find(slot);
  if (own != nullptr) fillRow(slot, own);
  cache.forEachRow([&](std::size_t owner, double* row) {
    if (owner == slot || !alive[owner]) return;
    if (own != nullptr) {
      std::copy_n(cache.values(own, owner), cache.attributes(), cache.values(row, slot));
      std::copy_n(cache.derived(own, owner), cache.derived(), cache.derived(row, slot));
    } else {
      computePair(owner, slot, cache.values(row, slot), cache.derived(row, slot));
    }
  });
}

std::pair<std::size_t, double> Learner::Impl::mostSimilar(std::size_t slot) const {
  std::size_t best = kNoSlot;
  double best_similarity = 0.0;
  for (std::size_t t = 0; t < slots.size(); ++t) {
    if (!alive[t] || t == slot) continue;
    const double similarity = combined(slot, t);
    if (best == kNoSlot || similarity > best_similarity ||
        (similarity == best_similarity && slots[t].id < slots[best].id)) {
      best = t;
      best_similarity = similarity;
    }
  }
  return {best, best_similarity};
}

ActionId Learner::Impl::randomAction(std::size_t slot, bool avoid_negative, bool& found) {
  const auto& experiences = slots[slot].experiences;
  return uniformAction(
      [&](ActionId a) { return !avoid_negative || experiences[a] != Experience::Negative; }, found);
}

bool Learner::Impl::claimedByOthers(std::size_t slot, ActionId action) const {
  for (std::size_t t = 0; t < slots.size(); ++t) {
    if (alive[t] && t != slot && slots[t].experiences[action] == Experience::Positive) {
      return true;
    }
  }
  return false;
}

ActionId Learner::Impl::unclaimedAction(std::size_t slot, bool& found) {
  const auto& experiences = slots[slot].experiences;
  return uniformAction(
      [&](ActionId a) {
        return experiences[a] != Experience::Negative && !claimedByOthers(slot, a);
      },
      found);
}

bool Learner::Impl::voteForAction(std::size_t slot, Decision& decision) {
  const Category& category = slots[slot];
  tallyVotes(slot);
  ActionId best = actions.size();
  for (ActionId a = 0; a < actions.size(); ++a) {
    if (category.experiences[a] == Experience::Negative || best_voter[a].second == kNoSlot) {
      continue;
    }
    if (votes[a] > 0.0 && (best == actions.size() || votes[a] > votes[best])) best = a;
  }
  if (best == actions.size()) return false;
  const std::size_t lender = best_voter[best].second;
  decision.action = best;
  decision.rule = SelectionRule::Analogy;
  decision.analogy = slots[lender].id;
  decision.analogy_similarity =
      vote_by_object ? objectSimilarity(slot, lender) : combined(slot, lender);
  return true;
}

ActionId Learner::Impl::bestVotedUntried(std::size_t slot, bool& found) {
  // As unclaimed-first, an action no other category needs comes first; but among those (or
  // among all, when every action is claimed) the votes still say which actions the categories
  // alike to the object failed with, and the least failed (highest score) are taken.
  const auto& experiences = slots[slot].experiences;
  auto claimed = [&](ActionId a) { return claimedByOthers(slot, a); };
  bool unclaimed_left = false;
  for (ActionId a = 0; a < actions.size(); ++a) {
    unclaimed_left |= experiences[a] != Experience::Negative && !claimed(a);
  }
  auto untried = [&](ActionId a) { return experiences[a] != Experience::Negative; };
  if (options.untried_choice == UntriedChoice::EvidenceFirst) {
    // The failures of alike categories first; the guess for an unlike object among the equally
    // failed only.
    double best = -std::numeric_limits<double>::infinity();
    for (ActionId a = 0; a < actions.size(); ++a) {
      if (untried(a)) best = std::max(best, votes[a]);
    }
    auto least_failed = [&](ActionId a) { return untried(a) && votes[a] == best; };
    bool unclaimed_among_them = false;
    for (ActionId a = 0; a < actions.size(); ++a) {
      unclaimed_among_them |= least_failed(a) && !claimed(a);
    }
    return uniformAction(
        [&](ActionId a) { return least_failed(a) && !(unclaimed_among_them && claimed(a)); },
        found);
  }
  auto eligible = [&](ActionId a) { return untried(a) && !(unclaimed_left && claimed(a)); };
  double best = -std::numeric_limits<double>::infinity();
  for (ActionId a = 0; a < actions.size(); ++a) {
    if (eligible(a)) best = std::max(best, votes[a]);
  }
  auto least_failed = [&](ActionId a) { return eligible(a) && votes[a] == best; };
  if (options.untried_ties == UntriedTies::Hypotheses && !unclaimed_left &&
      scoresHypotheses(options)) {
    // Every action is someone's, so the object is likelier one of a kind some category knows
    // than a new one: the categories alike to it in some set of features, each set heard as
    // well as it predicted so far, say which action it likely needs (D48).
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

bool Learner::Impl::votesByObject(std::size_t slot) const {
  // A category of one object is that object: the same similarities, from the cache (D58).
  const Category& category = slots[slot];
  return options.untried_analogy == UntriedAnalogy::Object && category.objects > 1 &&
         std::all_of(category.experiences.begin(), category.experiences.end(),
                     [](Experience e) { return e == Experience::None; });
}

double Learner::Impl::objectSimilarity(std::size_t slot, std::size_t t) const {
  const Category& other = slots[t];
  double sum = 0.0;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    const double value = featureSimilarity(object_points[f], 1, other.features[f], other.objects,
                                           options.feature_similarity);
    sum += weights[f] * value;
  }
  const std::span<const Experience> eb = not_content[t]
                                             ? leadingExperiences(other, leading_b)
                                             : std::span<const Experience>(other.experiences);
  sum += weights[schema.featureCount()] * experienceSimilarity(slots[slot].experiences, eb,
                                                               options.shared_negative,
                                                               options.distinct_positives);
  return sum / weights.total();
}

void Learner::Impl::tallyVotes(std::size_t slot) {
  votes.assign(actions.size(), 0.0);
  best_voter.assign(actions.size(), {0.0, kNoSlot});
  vote_by_object = votesByObject(slot);
  if (vote_by_object) {
    object_points.resize(schema.featureCount());
    for (std::size_t f = 0; f < schema.featureCount(); ++f) {
      object_points[f] = {IntervalVector::point(
          std::span<const double>(pending_values).subspan(schema.offset(f), schema.width(f)))};
    }
  }
  for (const std::size_t t : by_age) {
    if (t == slot) continue;
    const double similarity = vote_by_object ? objectSimilarity(slot, t) : combined(slot, t);
    const bool votes_at_all =
        options.analogy_from == AnalogyFrom::Positive ? similarity > 0.0 : similarity >= 0.0;
    if (!votes_at_all) continue;
    // Relative to the best possible similarity, so the weights stay finite for any tau.
    const double weight = std::exp((similarity - 1.0) / options.analogy_tau);
    const Category& voter = slots[t];
    for (ActionId a = 0; a < actions.size(); ++a) {
      // As much as it was rewarded: a full vote for a reward of +1 or -1 (D53). An action the
      // voter is not content with is no analogy to follow: it says, as far as it fell short of
      // the best, that the best is another action.
      if (voter.experiences[a] == Experience::Positive) {
        if (!contentWith(voter, a)) {
          votes[a] -= weight * (1.0 - voter.estimate(a));
          continue;
        }
        votes[a] += weight * voter.estimate(a);
        if (best_voter[a].second == kNoSlot || weight > best_voter[a].first) {
          best_voter[a] = {weight, t};
        }
      } else if (voter.experiences[a] == Experience::Negative) {
        votes[a] += weight * voter.estimate(a);
      }
    }
  }
}

void Learner::Impl::selectAction(std::size_t slot, Decision& decision) {
  const Category& category = slots[slot];
  const auto [similar_slot, similar_value] = mostSimilar(slot);
  decision.most_similar = similar_slot == kNoSlot ? kNoCategory : slots[similar_slot].id;
  decision.most_similar_similarity = similar_value;

  bool found = false;
  if (rng.bernoulli(options.rho_ra)) {
    decision.action = randomAction(slot, false, found);
    decision.rule = SelectionRule::Exploration;
    return;
  }
  // Rule 1: the category's own positive experience, the best rewarded one; unless it was
  // rewarded well below what the supervisor gives its best actions (D53).
  if (auto action = category.bestPositiveAction()) {
    if (seeksBetter(category, *action) && tryBetterAction(slot, decision)) return;
    decision.action = *action;
    decision.rule = SelectionRule::OwnExperience;
    return;
  }
  if (options.analogy_rule == AnalogyRule::EvidenceVote) {
    if (voteForAction(slot, decision)) return;
  } else {
    // Rule 2: borrow from positively similar categories, most similar first; never an action
    // that failed with this category or with the most similar one.
    ranking.clear();
    for (std::size_t t = 0; t < slots.size(); ++t) {
      if (!alive[t] || t == slot) continue;
      const double similarity = combined(slot, t);
      const bool lends =
          options.analogy_from == AnalogyFrom::Positive ? similarity > 0.0 : similarity >= 0.0;
      if (lends) ranking.emplace_back(similarity, t);
    }
    std::sort(ranking.begin(), ranking.end(), [this](const auto& x, const auto& y) {
      if (x.first != y.first) return x.first > y.first;
      return slots[x.second].id < slots[y.second].id;
    });
    if (!ranking.empty()) {
      const Category& top = slots[ranking.front().second];
      for (const auto& [similarity, t] : ranking) {
        const Category& other = slots[t];
        // Its best rewarded action that may be lent (the first where rewards were +1 or -1).
        std::optional<ActionId> lent;
        for (ActionId a = 0; a < actions.size(); ++a) {
          if (other.experiences[a] != Experience::Positive) continue;
          if (category.experiences[a] == Experience::Negative) continue;
          if (top.experiences[a] == Experience::Negative) continue;
          if (!contentWith(other, a)) continue;
          if (!lent || other.estimate(a) > other.estimate(*lent)) lent = a;
        }
        if (!lent) continue;
        decision.action = *lent;
        decision.rule = SelectionRule::Analogy;
        decision.analogy = other.id;
        decision.analogy_similarity = similarity;
        return;
      }
    }
  }
  // Rule 3: a random action that has not failed with this category; from a supervisor who
  // lapses, perhaps one that did (D63).
  if (retriesFailed(slot, decision)) return;
  if (options.untried_choice == UntriedChoice::LeastFailed ||
      options.untried_choice == UntriedChoice::EvidenceFirst) {
    if (options.analogy_rule != AnalogyRule::EvidenceVote) tallyVotes(slot);
    decision.action = bestVotedUntried(slot, found);
    if (found) {
      decision.rule = SelectionRule::Untried;
      return;
    }
  }
  if (options.untried_choice == UntriedChoice::UnclaimedFirst) {
    decision.action = unclaimedAction(slot, found);
    if (found) {
      decision.rule = SelectionRule::Untried;
      return;
    }
  }
  decision.action = randomAction(slot, true, found);
  decision.rule = SelectionRule::Untried;
  if (!found) {
    decision.action = options.lapses == Lapses::Doubt ? leastFailedAction(slot, found)
                                                      : randomAction(slot, false, found);
    decision.rule = SelectionRule::AllNegative;
  }
}

// ---------------------------------------------------------------------------------------------

Learner::Learner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Learner::Learner(const Learner& other) : impl_(std::make_unique<Impl>(*other.impl_)) {
  impl_->listener = nullptr;  // a copy is a new learner; it does not report to the original's
}
Learner& Learner::operator=(const Learner& other) {
  if (this != &other) {
    auto listener = std::move(impl_->listener);
    impl_ = std::make_unique<Impl>(*other.impl_);
    impl_->listener = std::move(listener);
  }
  return *this;
}
Learner::Learner(Learner&&) noexcept = default;
Learner& Learner::operator=(Learner&&) noexcept = default;
Learner::~Learner() = default;

Result<Learner> Learner::create(Schema schema,
                                ActionSet actions,
                                LearnerOptions options,
                                std::uint64_t seed) {
  if (auto error = options.validate()) return *error;
  if (schema.featureCount() == 0) {
    return Error{ErrorCode::InvalidArgument, "learner: the schema has no features"};
  }
  if (actions.size() == 0) return Error{ErrorCode::InvalidArgument, "learner: no actions"};
  return Learner(std::make_unique<Impl>(std::move(schema), std::move(actions), options, seed));
}

Result<Decision> Learner::perceive(std::span<const double> object) {
  Impl& m = *impl_;
  if (auto status = m.schema.validateObject(object); !status) return status.error();
  m.events.clear();
  m.has_pending = false;
  ++m.step;
  std::copy(object.begin(), object.end(), m.pending_values.begin());

  Decision decision;
  decision.step = m.step;
  std::size_t slot = m.findFittingSlot(object);
  if (slot != kNoSlot) {
    m.countObject(slot, object);
    m.emit({Event::Kind::Assigned, m.step, m.slots[slot].id});
  } else {
    slot = m.createCategory(object);
    decision.new_category = true;
    m.emit({Event::Kind::Created, m.step, m.slots[slot].id});
  }
  decision.category = m.slots[slot].id;
  m.selectAction(slot, decision);
  m.pending = decision;
  m.has_pending = true;
  return decision;
}

Result<RewardSummary> Learner::reward(const Decision& decision, Reward reward) {
  if (reward != Reward::Positive && reward != Reward::Negative && reward != Reward::Neutral) {
    return Error{ErrorCode::InvalidInput, "reward: not a reward value"};
  }
  return this->reward(decision, valueOf(reward));
}

Result<RewardSummary> Learner::reward(const Decision& decision, double value) {
  Impl& m = *impl_;
  if (!(value >= -1.0 && value <= 1.0)) {
    return Error{ErrorCode::InvalidInput,
                 "reward: " + formatRewardValue(value) + " is not a number in [-1, 1]"};
  }
  if (!m.has_pending) {
    return Error{ErrorCode::InvalidInput, "reward: no decision is waiting for a reward"};
  }
  if (decision.step != m.pending.step || decision.category != m.pending.category) {
    return Error{ErrorCode::InvalidInput,
                 "reward: the decision of step " + std::to_string(decision.step) +
                     " is stale; only step " + std::to_string(m.pending.step) + " can be rewarded"};
  }
  if (decision.action >= m.actions.size()) {
    return Error{ErrorCode::InvalidInput, "reward: action index " +
                                              std::to_string(decision.action) + " is unknown (" +
                                              std::to_string(m.actions.size()) + " actions)"};
  }
  m.events.clear();
  m.has_pending = false;
  RewardSummary summary = m.applyReward(decision, value);
  // After the reward, so that its events (which a store writes and its history keeps) hold
  // the categories that fade; the object's own category, just seen, never does.
  summary.faded = m.fadeUnseen();
  return summary;
}

std::span<const Event> Learner::lastEvents() const { return impl_->events; }

void Learner::setEventListener(std::function<void(const Event&)> listener) {
  impl_->listener = std::move(listener);
}

const Schema& Learner::schema() const { return impl_->schema; }
const ActionSet& Learner::actions() const { return impl_->actions; }
const LearnerOptions& Learner::options() const { return impl_->options; }

LearnerOptions Learner::activeOptions() const {
  LearnerOptions active = impl_->options;
  active.theta_mc = impl_->plasticity.theta_mc;
  active.delta_aw = impl_->plasticity.delta_aw;
  active.theta_wc = impl_->plasticity.theta_wc;
  active.weight_evidence = impl_->plasticity.weight_evidence;
  return active;
}

std::uint64_t Learner::worldChanges() const { return impl_->world_changes; }
std::uint64_t Learner::step() const { return impl_->step; }
const Decision* Learner::pendingDecision() const {
  return impl_->has_pending ? &impl_->pending : nullptr;
}

std::size_t Learner::categoryCount() const {
  return static_cast<std::size_t>(std::count(impl_->alive.begin(), impl_->alive.end(), 1));
}

std::vector<CategoryId> Learner::categoryIds() const {
  std::vector<CategoryId> ids;
  for (std::size_t s = 0; s < impl_->slots.size(); ++s) {
    if (impl_->alive[s]) ids.push_back(impl_->slots[s].id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

const Category* Learner::findCategory(CategoryId id) const {
  if (id >= impl_->slot_of_id.size() || impl_->slot_of_id[id] == kNoSlot) return nullptr;
  return &impl_->slots[impl_->slot_of_id[id]];
}

std::span<const double> Learner::weights() const { return impl_->weights.values(); }

double Learner::similarity(CategoryId a, CategoryId b) const {
  return impl_->combined(impl_->slotOf(a), impl_->slotOf(b));
}

std::vector<double> Learner::attributeSimilarities(CategoryId a, CategoryId b) const {
  const std::size_t s = impl_->slotOf(a);
  const std::size_t t = impl_->slotOf(b);
  if (s == t) return std::vector<double>(impl_->attributeCount(), 1.0);
  const auto values = impl_->pairValues(s, t);
  return {values.begin(), values.end()};
}

std::vector<double> Learner::similarityMatrix() const {
  const auto ids = categoryIds();
  std::vector<double> matrix;
  matrix.reserve(ids.size() * ids.size());
  for (CategoryId a : ids) {
    for (CategoryId b : ids) matrix.push_back(similarity(a, b));
  }
  return matrix;
}

}  // namespace hybridcat::knowledge
