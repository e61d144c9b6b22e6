// Reward processing (paper: Reward Processing and Knowledge Generalization, Dynamic Weight
// Adaption): experiences, splits, weight adaption and the merge loop.

#include <algorithm>
#include <limits>

#include "learner_impl.h"

namespace hybridcat::knowledge {

RewardSummary Learner::Impl::applyReward(const Decision& decision, double value) {
  const Reward reward = signOf(value);
  RewardSummary summary;
  std::size_t slot = slotOf(decision.category);
  const std::size_t rewarded_slot = slot;
  const ActionId action = decision.action;
  const Experience stored = slots[slot].experiences[action];
  const Experience received = toExperience(reward);
  // Whether the object's kind had been rewarded for a positive experience that this reward
  // may overturn (D65): in a category of its own, by the reward that set it; split off from
  // one of several kinds, by agreeing rewards of its own beyond the one that the doubted
  // failure before this one outweighs (a kind that confirmed an experience is split off only
  // once its doubt is upheld, and its new category counts only this failure).
  const bool may_overturn = stored == Experience::Positive && received == Experience::Negative;
  std::uint32_t agreed_by_kind = 0;
  if (const JointVector* kind = may_overturn ? objectJoint(slot) : nullptr;
      kind != nullptr && action < kind->agreed.size()) {
    agreed_by_kind = kind->agreed[action];
  }
  const bool signed_reward = received == Experience::Positive || received == Experience::Negative;
  const bool weighs_lapses = options.lapses == Lapses::Doubt && signed_reward;
  if (weighs_lapses) ++rewards_heard;
  const bool doubted = weighs_lapses && doubtsReward(slot, action, received);
  // Both read what the categories knew before this reward.
  const bool scored = scoresHypotheses(options) && signed_reward;
  if (scored) witnessHypotheses(slot, action, received == Experience::Positive ? 1 : -1);
  weighVolatility(false);  // the object; a change it shows weighs in forgetOtherExperiences()
  // A doubted reward still speaks to the change detector: at a change of the rules the
  // doubts of several categories add up, where lapses stay isolated. From a supervisor seen to
  // lapse, two lapses in a row would add up as well; with doubted_surprise = withheld such a
  // reward says nothing until the next one of its category and action upholds it, and then
  // that one speaks (D62). One that took another kind's doubt over speaks: it is the second
  // contradiction in a row, as at a change of the category's rule (D64).
  const bool withheld = doubted && !doubt_taken_over && lapses_seen > 0 &&
                        options.doubted_surprise == DoubtedSurprise::Withheld;
  const bool world_changed = !withheld && detectsChange(slot, action, received);
  if (doubted && !world_changed) {
    holdDoubt(slot, action);
    summary.doubted = true;
    summary.object_category = slots[slot].id;
    emit({Event::Kind::Doubted, step, slots[slot].id});
    return summary;
  }
  // After a change the scores start again (forgetOtherExperiences()), this reward unscored.
  if (!world_changed && scored) scoreHypotheses();
  if (world_changed) {
    // The categories most alike to the object were confidently wrong: what every category
    // learned is stale, and this object's reward is the first thing known of the new rule.
    forgetOtherExperiences(slot, slot);
    clearExperiences(slots[slot]);
    forgetAgreement(slots[slot]);
    slots[slot].experiences[action] = received;
    summary.experience_changed = true;
  } else if (stored == Experience::None) {
    // Weight adaption, case 3: a first experience that contradicts the most similar category's.
    const auto [similar, similarity] = mostSimilar(slot);
    (void)similarity;
    if (similar != kNoSlot && contradicts(slots[similar].experiences[action], received)) {
      adaptWeights(mostResponsibleAttribute(slot, similar), WeightCause::Contradiction, slot,
                   similar, summary);
    }
    // An analogy from a category this similar was as good as the object's own experience: its
    // failure shows that the world changed.
    if (const std::size_t lender = contradictedLender(decision, received); lender != kNoSlot) {
      forgetOtherExperiences(slot, lender);
      clearExperiences(slots[slot]);
      forgetAgreement(slots[slot]);
    }
    slots[slot].experiences[action] = received;
    summary.experience_changed = true;
  } else if (contradicts(stored, received) && options.contradiction != Contradiction::Split &&
             holdsOnlyPending(slot)) {
    // What the supervisor wants of this object changed, so everything else known about it is
    // stale as well. With identical_change = world the world changed, and with world_change =
    // forget-all so is what every other category learned; where lapses are doubted, an
    // experience that only the reward which set it stood for may have been the lapse, and then
    // the object relearns and the change detector decides about the world. With `category` the
    // detector always decides: one kind's rule, or two slips, say nothing of the others.
    const bool once_rewarded =
        options.lapses == Lapses::Doubt && slots[slot].confirmations[action] < 2;
    const std::uint64_t changes_before = world_changes;
    if (!once_rewarded && declaresWorldChange()) forgetOtherExperiences(slot, slot);
    clearExperiences(slots[slot]);
    forgetAgreement(slots[slot]);
    slots[slot].experiences[action] = received;
    summary.experience_changed = true;
    // Without a change of world the category relearns alone, and the history says so.
    if (world_changes == changes_before) emit({Event::Kind::Relearned, step, slots[slot].id});
  } else if (contradicts(stored, received) &&
             options.contradiction == Contradiction::OverwriteRepeated &&
             slots[slot].contradictions[action] > 0) {
    // Contradicted again before any confirmation: not a misfit but a new wish for the part of
    // the category that is like the object.
    slot = relearnPartOf(slot, action, received, summary);
  } else if (contradicts(stored, received)) {
    ++slots[slot].contradictions[action];
    slot = splitObjectOff(slot, action, reward);
    summary.split = true;
    const std::size_t from = slot_of_id[decision.category];  // kNoSlot if the split emptied it
    if (from != kNoSlot) {
      // Weight adaption, case 2: the pair looked alike but is not.
      adaptWeights(mostResponsibleAttribute(from, slot), WeightCause::Split, from, slot, summary);
    }
  } else if (stored == received && received != Experience::Neutral) {
    slots[slot].contradictions[action] = 0;  // confirmed
  } else if (stored == Experience::Neutral && received != Experience::Neutral) {
    slots[slot].experiences[action] = received;  // one neutral: keep the other
    summary.experience_changed = true;
  }
  // Same reward, or a neutral one against a kept reward: nothing to learn.
  if (options.reward_values == RewardValues::Estimate) {
    countRewardValue(slot, action, value, summary.experience_changed || slot != rewarded_slot);
  }

  if (weighs_lapses) recordAgreement(slot, action, received, summary);
  // A world change left nothing that the old experience knew.
  if (may_overturn && !world_changed && (slot == rewarded_slot || agreed_by_kind >= 2)) {
    recordOverturn(slot, action);
  }
  if (summary.experience_changed) {
    recomputeRow(slot);
    markDirty(slot);
  }
  if (plasticity.weight_evidence == WeightEvidence::EveryWitness &&
      received != Experience::Neutral) {
    weighWitnesses(slot, action, received, summary);
  }
  const CategoryId object_id = slots[slot].id;
  runMergeLoop(summary);
  // Follow the object through the merges to report where it ended up.
  CategoryId where = object_id;
  for (const Event& event : events) {
    if (event.kind == Event::Kind::Merged && event.other == where) where = event.category;
  }
  summary.object_category = where;
  return summary;
}

void Learner::Impl::forgetOtherExperiences(std::size_t slot, std::size_t witness) {
  if (options.world_change != WorldChange::ForgetAll) return;
  const CategoryId object_id = slots[slot].id;
  const CategoryId witness_id = slots[witness].id;
  const bool restart = options.world_change_categories == WorldChangeCategories::Restart;
  for (std::size_t t = 0; t < slots.size(); ++t) {
    if (!alive[t] || t == slot) continue;
    if (restart) {
      const CategoryId gone = slots[t].id;
      removeSlot(t);
      emit({Event::Kind::Removed, step, gone});
      continue;
    }
    auto& other = slots[t].experiences;
    if (std::all_of(other.begin(), other.end(),
                    [](Experience e) { return e == Experience::None; })) {
      continue;
    }
    clearExperiences(slots[t]);
    forgetAgreement(slots[t]);
    recomputeRow(t);
    markDirty(t);
  }
  if (restart) {
    // The object's category starts again from the object alone (its id stays, so the pending
    // decision still names it).
    slots[slot] = categoryOf(object_id, pending_values);
    std::fill(pending_vectors.begin(), pending_vectors.end(), 0);
    recomputeRow(slot);
    markDirty(slot);
  }
  if (options.world_change_weights == WorldChangeWeights::Equalize && weights.equalizeFeatures()) {
    weights_changed = true;
  }
  // The hypotheses were scored on experiences that are gone, and the evidence is spent.
  std::fill(hypothesis_scores.begin(), hypothesis_scores.end(), 0.0);
  change_evidence = 0.0;
  last_surprised = kNoCategory;
  ++world_changes;
  weighVolatility(true);
  updatePlasticity();
  emit({Event::Kind::WorldChanged, step, object_id, witness_id});
}

std::size_t Learner::Impl::contradictedLender(const Decision& decision, Experience received) const {
  if (options.world_change != WorldChange::ForgetAll || plasticity.theta_wc >= 1.0) return kNoSlot;
  if (decision.rule != SelectionRule::Analogy) return kNoSlot;
  if (decision.analogy_similarity < plasticity.theta_wc) return kNoSlot;
  const std::size_t lender = slot_of_id[decision.analogy];
  if (lender == kNoSlot || !contradicts(slots[lender].experiences[decision.action], received)) {
    return kNoSlot;
  }
  return lender;
}

void Learner::Impl::weighWitnesses(std::size_t slot,
                                   ActionId action,
                                   Experience received,
                                   RewardSummary& summary) {
  // Every category that tried the action testifies about which features matter. Two failures
  // say nothing (see SharedNegative::NoEvidence).
  const std::size_t features = schema.featureCount();
  // Oldest first (by_age): each move depends on the weights the earlier ones left.
  for (const std::size_t t : by_age) {
    if (t == slot) continue;
    const Experience theirs = slots[t].experiences[action];
    if (theirs == Experience::None || theirs == Experience::Neutral) continue;
    if (theirs == Experience::Negative && received == Experience::Negative) continue;
    const bool agree = theirs == received;
    const auto values = pairValues(slot, t);
    for (std::size_t f = 0; f < features; ++f) {
      // Agreeing categories lose what tells them apart; disagreeing ones what they share.
      if (agree ? values[f] > 0.0 : values[f] <= 0.0) continue;
      const double moved = weights.decreaseAmongFeatures(f, plasticity.delta_aw);
      if (moved <= 0.0) continue;
      weights_changed = true;
      ++summary.weight_adaptions;
      Event event{Event::Kind::WeightsAdapted, step, slots[slot].id, slots[t].id};
      event.cause = WeightCause::Witness;
      event.attribute = f;
      event.amount = moved;
      emit(event);
    }
  }
}

std::size_t Learner::Impl::relearnPartOf(std::size_t slot,
                                         ActionId action,
                                         Experience received,
                                         RewardSummary& summary) {
  // The part is what the object's vectors hold: as many objects as the smallest of them (the
  // members are not stored, only the counts per vector of each feature).
  std::int64_t part = slots[slot].objects;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    part = std::min(part, slots[slot].features[f][pending_vectors[f]].count);
  }
  // With joints the part is exact: the objects that showed the object's combination.
  for (const JointVector& joint : slots[slot].joints) {
    if (std::equal(joint.vectors.begin(), joint.vectors.end(), pending_vectors.begin())) {
      part = joint.count;
    }
  }
  const CategoryId from_id = slots[slot].id;
  std::fill(slots[slot].contradictions.begin(), slots[slot].contradictions.end(), 0u);
  if (part == slots[slot].objects) {
    clearExperiences(slots[slot]);
    slots[slot].experiences[action] = received;
    summary.experience_changed = true;
    emit({Event::Kind::Relearned, step, from_id});
    return slot;
  }
  const std::vector<std::size_t> object_vectors = pending_vectors;  // createCategory resets it
  const std::size_t created = createCategory(pending_values);
  Category& whole = slots[slot];
  Category& piece = slots[created];
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    piece.features[f] = {whole.features[f][object_vectors[f]]};
    piece.features[f].front().count = part;
  }
  for (JointVector& joint : piece.joints) joint.count = part;
  takeObjects(whole, object_vectors, part);
  piece.objects = part;
  // The part's objects came as early as the whole's (decay reads the span).
  if (whole.first_seen != 0) piece.first_seen = whole.first_seen;
  piece.experiences[action] = received;
  recomputeRow(slot);
  markDirty(slot);
  recomputeRow(created);
  markDirty(created);
  summary.split = true;
  emit({Event::Kind::Split, step, piece.id, from_id});
  emit({Event::Kind::Relearned, step, piece.id});
  return created;
}

void Learner::Impl::takeObjects(Category& category,
                                std::span<const std::size_t> vectors,
                                std::int64_t count) const {
  for (JointVector& joint : category.joints) {
    if (std::equal(joint.vectors.begin(), joint.vectors.end(), vectors.begin())) {
      joint.count -= count;
    }
  }
  std::erase_if(category.joints, [](const JointVector& joint) { return joint.count <= 0; });
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    auto& feature = category.features[f];
    const std::size_t v = vectors[f];
    feature[v].count -= count;
    if (feature[v].count > 0) continue;
    feature.erase(feature.begin() + static_cast<std::ptrdiff_t>(v));
    // No joint names the vector any more; the later ones move down.
    for (JointVector& joint : category.joints) {
      if (joint.vectors[f] > v) --joint.vectors[f];
    }
  }
  category.objects -= count;
}

bool Learner::Impl::holdsOnlyPending(std::size_t slot) const {
  const Category& category = slots[slot];
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    if (category.features[f].size() != 1) return false;
    const auto& bounds = category.features[f].front().bounds;
    for (std::size_t c = 0; c < bounds.size(); ++c) {
      const double v = pending_values[schema.offset(f) + c];
      if (bounds[c].lower != v || bounds[c].upper != v) return false;
    }
  }
  return true;
}

std::size_t Learner::Impl::splitObjectOff(std::size_t slot, ActionId action, Reward reward) {
  const CategoryId from_id = slots[slot].id;
  {
    Category& category = slots[slot];
    takeObjects(category, pending_vectors, 1);
  }
  const bool emptied = slots[slot].objects == 0;
  if (!emptied) {
    recomputeRow(slot);
    markDirty(slot);
  }
  const std::size_t created = createCategory(pending_values);
  slots[created].experiences[action] = toExperience(reward);
  recomputeRow(created);
  emit({Event::Kind::Split, step, slots[created].id, from_id});
  if (emptied) {
    removeSlot(slot);
    emit({Event::Kind::Removed, step, from_id});
  }
  return created;
}

void Learner::Impl::adaptWeights(std::size_t attribute,
                                 WeightCause cause,
                                 std::size_t s,
                                 std::size_t t,
                                 RewardSummary& summary) {
  // The belief over hypotheses sets the feature weights; the paper's cases would fight it.
  if (plasticity.weight_evidence == WeightEvidence::Hypotheses) return;
  const double moved = weights.decrease(attribute, plasticity.delta_aw);
  if (moved <= 0.0) return;
  weights_changed = true;
  ++summary.weight_adaptions;
  Event event{Event::Kind::WeightsAdapted, step, slots[s].id, slots[t].id};
  event.cause = cause;
  event.attribute = attribute;
  event.amount = moved;
  emit(event);
}

std::size_t Learner::Impl::mostResponsibleAttribute(std::size_t s, std::size_t t) const {
  // The attribute contributing most to the (weighted) similarity; the first on a tie.
  const auto values = pairValues(s, t);
  std::size_t best = 0;
  for (std::size_t a = 1; a < values.size(); ++a) {
    if (weights[a] * values[a] > weights[best] * values[best]) best = a;
  }
  return best;
}

std::size_t Learner::Impl::mostDifferentAttribute(std::size_t s, std::size_t t) const {
  // The attribute in which the two categories differ most: the lowest unweighted similarity.
  const auto values = pairValues(s, t);
  return static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());
}

double Learner::Impl::featureOnlySimilarity(std::size_t s, std::size_t t) const {
  const auto values = pairValues(s, t);
  double sum = 0.0, total = 0.0;
  for (std::size_t f = 0; f + 1 < values.size(); ++f) {
    sum += weights[f] * values[f];
    total += weights[f];
  }
  return total > 0.0 ? sum / total : 0.0;
}

double Learner::Impl::mostAlikeInFeatures(std::size_t s) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const std::size_t t : by_age) {
    if (t != s) best = std::max(best, featureOnlySimilarity(s, t));
  }
  return best;
}

namespace {
// With every other action failed, the one left untried is the category's (D58).
Experience impliedExperience(std::span<const Experience> experiences, std::size_t action) {
  if (experiences[action] != Experience::None) return experiences[action];
  for (std::size_t other = 0; other < experiences.size(); ++other) {
    if (other != action && experiences[other] != Experience::Negative) return Experience::None;
  }
  return Experience::Positive;
}
}  // namespace

bool Learner::Impl::impliedConflict(std::span<const Experience> a,
                                    std::span<const Experience> b) const {
  if (a.size() < 2) return false;
  for (std::size_t action = 0; action < a.size(); ++action) {
    if (contradicts(impliedExperience(a, action), impliedExperience(b, action))) return true;
  }
  return false;
}

bool Learner::Impl::mergeable(std::size_t s, std::size_t t) const {
  const auto a = leadingExperiences(slots[s], merging_a);
  const auto b = leadingExperiences(slots[t], merging_b);
  if (options.untried_merge == UntriedMerge::Wait) {
    // Its own experiences: a positive one the leading view hides as lesser (D53) was rewarded.
    auto untried = [](const Category& category) {
      return std::all_of(category.experiences.begin(), category.experiences.end(),
                         [](Experience e) { return e == Experience::None; });
    };
    if (untried(slots[s]) || untried(slots[t])) return false;
  }
  bool a_positive = false, b_positive = false, shared_positive = false, conflict = false;
  for (std::size_t action = 0; action < a.size(); ++action) {
    // A good action and a better one are not the same experience (D53).
    const bool unlike = differInDegree(slots[s], slots[t], action);
    conflict |= contradicts(a[action], b[action]) || unlike;
    a_positive |= a[action] == Experience::Positive;
    b_positive |= b[action] == Experience::Positive;
    shared_positive |=
        a[action] == Experience::Positive && b[action] == Experience::Positive && !unlike;
  }
  if (options.implied_positive == ImpliedPositive::Conflicts && impliedConflict(a, b)) {
    return false;
  }
  if (options.merge_span == MergeSpan::OneFeature) {
    // Merged, the category would hold every combination of its parts' vectors: a pair that
    // differs in two features would admit objects that neither held.
    const auto values = pairValues(s, t);
    std::size_t differing = 0;
    for (std::size_t f = 0; f + 1 < values.size(); ++f) {
      if (values[f] <= 0.0) ++differing;
    }
    if (differing > 1) return false;
  }
  switch (options.merge_evidence) {
    case MergeEvidence::Similarity:
      break;
    case MergeEvidence::SharedPositive:
      if (!shared_positive && (a_positive && b_positive)) return false;
      if (!shared_positive) {
        const double alike = featureOnlySimilarity(s, t);
        if (alike < options.theta_mn) return false;
        // A side without a positive action joins only what it looks most like (D60).
        if (options.feature_merge == FeatureMerge::Nearest &&
            ((!a_positive && alike < mostAlikeInFeatures(s)) ||
             (!b_positive && alike < mostAlikeInFeatures(t)))) {
          return false;
        }
      }
      break;
    case MergeEvidence::SamePositives:
      if (a_positive != b_positive || (a_positive && !shared_positive)) return false;
      break;
    case MergeEvidence::OnePositive:
      if (!a_positive && !b_positive) return false;
      break;
  }
  switch (options.merge_conflict) {
    case MergeConflict::KeepLarger:
      return true;
    case MergeConflict::Refuse:
      return !conflict;
    case MergeConflict::RefuseDistinct:
      return !conflict && !(a_positive && b_positive && !shared_positive);
  }
  return true;
}

bool Learner::Impl::confirmedAlike(std::size_t s, std::size_t t) const {
  const double needed = options.merge_confirmations;
  if (needed <= 0.0) return false;
  const Category& a = slots[s];
  const Category& b = slots[t];
  for (ActionId action = 0; action < actions.size(); ++action) {
    if (a.experiences[action] == Experience::Positive &&
        b.experiences[action] == Experience::Positive &&
        static_cast<double>(a.confirmations[action]) >= needed &&
        static_cast<double>(b.confirmations[action]) >= needed) {
      return true;
    }
  }
  return false;
}

std::pair<std::size_t, std::size_t> Learner::Impl::mergeCandidate() const {
  // Without a weight change only pairs touching a changed category can have crossed theta_mc,
  // because every other pair was below it after the previous check. With merge_check =
  // touched, and bounded in a graph of more than kMergeCheckAllPairsUpTo categories, that is
  // all it looks at, so a step costs the same whether the weights moved or not.
  const bool every_pair =
      weights_changed && (options.merge_check == MergeCheck::AllPairs ||
                          (options.merge_check == MergeCheck::Bounded &&
                           slots.size() - free_slots.size() <= kMergeCheckAllPairsUpTo));
  std::pair<std::size_t, std::size_t> best{kNoSlot, kNoSlot};
  double best_similarity = -std::numeric_limits<double>::infinity();
  auto consider = [&](std::size_t s, std::size_t t) {
    const double similarity = combined(s, t);
    // Categories the rewards have shown to be one kind for acting need only not be unlike
    // (D54); theta_mc = 1 still means that nothing merges but the identical.
    const bool relaxed =
        plasticity.theta_mc > 0.0 && plasticity.theta_mc < 1.0 && confirmedAlike(s, t);
    const double threshold = relaxed ? 0.0 : plasticity.theta_mc;
    if (similarity < threshold) return;
    CategoryId lo = std::min(slots[s].id, slots[t].id);
    CategoryId hi = std::max(slots[s].id, slots[t].id);
    bool better = best.first == kNoSlot || similarity > best_similarity;
    if (!better && similarity == best_similarity) {
      const CategoryId best_lo = std::min(slots[best.first].id, slots[best.second].id);
      const CategoryId best_hi = std::max(slots[best.first].id, slots[best.second].id);
      better = lo < best_lo || (lo == best_lo && hi < best_hi);
    }
    if (better && mergeable(s, t)) {
      best = slots[s].id < slots[t].id ? std::pair{s, t} : std::pair{t, s};
      best_similarity = similarity;
    }
  };
  if (every_pair) {
    for (std::size_t s = 0; s < slots.size(); ++s) {
      if (!alive[s]) continue;
      for (std::size_t t = s + 1; t < slots.size(); ++t) {
        if (alive[t]) consider(s, t);
      }
    }
  } else {
    for (std::size_t s : dirty) {
      if (!alive[s]) continue;
      for (std::size_t t = 0; t < slots.size(); ++t) {
        if (alive[t] && t != s) consider(s, t);
      }
    }
  }
  return best;
}

std::vector<std::uint32_t> Learner::Impl::mergeFeatureVectors(
    std::vector<IntervalVector>& vectors) const {
  // Where each vector ends up, for the joints that name it.
  std::vector<std::uint32_t> where(vectors.size());
  for (std::size_t i = 0; i < where.size(); ++i) where[i] = static_cast<std::uint32_t>(i);
  // Closest pair first, while one is within theta_mf.
  while (vectors.size() > 1) {
    std::size_t best_p = 0, best_q = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < vectors.size(); ++p) {
      for (std::size_t q = p + 1; q < vectors.size(); ++q) {
        const double distance = intervalDistance(vectors[p].bounds, vectors[q].bounds);
        if (distance < best_distance) {
          best_distance = distance;
          best_p = p;
          best_q = q;
        }
      }
    }
    if (best_distance > options.theta_mf) break;
    vectors[best_p].absorb(vectors[best_q]);
    vectors.erase(vectors.begin() + static_cast<std::ptrdiff_t>(best_q));
    for (std::uint32_t& w : where) {
      if (w == best_q) {
        w = static_cast<std::uint32_t>(best_p);
      } else if (w > best_q) {
        --w;
      }
    }
  }
  return where;
}

void Learner::Impl::mergeInto(std::size_t keep, std::size_t absorb) {
  Category& kept = slots[keep];
  const Category& gone = slots[absorb];
  const bool gone_is_larger = gone.objects > kept.objects;
  for (std::size_t a = 0; a < kept.experiences.size(); ++a) {
    Experience& mine = kept.experiences[a];
    const Experience theirs = gone.experiences[a];
    const bool mine_is_empty =
        mine == Experience::None || (mine == Experience::Neutral && theirs != Experience::None);
    if (mine_is_empty || (contradicts(mine, theirs) && gone_is_larger)) {
      mine = theirs;
      kept.estimates[a] = gone.estimates[a];
      kept.rewarded[a] = gone.rewarded[a];
      // What confirmed the experience it had is no agreement with the one it takes.
      kept.confirmations[a] = gone.confirmations[a];
      kept.doubted[a] = gone.doubted[a];
      for (JointVector& joint : kept.joints) {
        if (a < joint.agreed.size()) joint.agreed[a] = 0;
        dropDoubt(joint, a);
        dropOverturned(joint, a);
      }
    } else if (mine == theirs) {
      poolEstimates(kept, gone, a);
      kept.confirmations[a] += gone.confirmations[a];
      kept.doubted[a] = std::max(kept.doubted[a], gone.doubted[a]);
    }
  }
  // A category restored without joints leaves the merged one without them.
  const bool joints_known = !kept.joints.empty() && !gone.joints.empty();
  std::vector<JointVector> joints = kept.joints;
  if (joints_known) {
    for (JointVector joint : gone.joints) {
      for (std::size_t f = 0; f < joint.vectors.size(); ++f) {
        joint.vectors[f] += static_cast<std::uint32_t>(kept.features[f].size());
      }
      for (std::size_t a = 0; a < joint.agreed.size(); ++a) {
        if (kept.experiences[a] != gone.experiences[a]) joint.agreed[a] = 0;
      }
      for (std::size_t a = 0; a < joint.doubted.size(); ++a) {
        if (kept.experiences[a] != gone.experiences[a]) dropDoubt(joint, a);
      }
      for (std::size_t a = 0; a < joint.overturned.size(); ++a) {
        if (kept.experiences[a] != gone.experiences[a]) dropOverturned(joint, a);
      }
      joints.push_back(std::move(joint));
    }
  }
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    kept.features[f].insert(kept.features[f].end(), gone.features[f].begin(),
                            gone.features[f].end());
    const std::vector<std::uint32_t> where = mergeFeatureVectors(kept.features[f]);
    for (JointVector& joint : joints) joint.vectors[f] = where[joint.vectors[f]];
  }
  kept.joints.clear();
  if (joints_known) {
    // Vectors that merged may make two joints one.
    for (JointVector& joint : joints) {
      const auto same =
          std::find_if(kept.joints.begin(), kept.joints.end(),
                       [&](const JointVector& j) { return j.vectors == joint.vectors; });
      if (same == kept.joints.end()) {
        kept.joints.push_back(std::move(joint));
      } else {
        same->count += joint.count;
        if (same->agreed.size() < joint.agreed.size()) same->agreed.resize(joint.agreed.size(), 0);
        for (std::size_t a = 0; a < joint.agreed.size(); ++a) same->agreed[a] += joint.agreed[a];
        if (same->doubted.size() < joint.doubted.size()) {
          same->doubted.resize(joint.doubted.size(), 0);
        }
        for (std::size_t a = 0; a < joint.doubted.size(); ++a) {
          same->doubted[a] = std::max(same->doubted[a], joint.doubted[a]);
        }
        if (same->overturned.size() < joint.overturned.size()) {
          same->overturned.resize(joint.overturned.size(), 0);
        }
        for (std::size_t a = 0; a < joint.overturned.size(); ++a) {
          same->overturned[a] = std::max(same->overturned[a], joint.overturned[a]);
        }
      }
    }
  }
  kept.objects += gone.objects;
  if (gone.first_seen != 0) {
    kept.first_seen =
        kept.first_seen == 0 ? gone.first_seen : std::min(kept.first_seen, gone.first_seen);
  }
  kept.last_seen = std::max(kept.last_seen, gone.last_seen);
  const CategoryId gone_id = gone.id;
  removeSlot(absorb);
  recomputeRow(keep);
  markDirty(keep);
  emit({Event::Kind::Merged, step, kept.id, gone_id});
}

void Learner::Impl::runMergeLoop(RewardSummary& summary) {
  while (true) {
    const auto [keep, absorb] = mergeCandidate();
    if (keep == kNoSlot) break;
    // Weight adaption, case 1: lower the attribute in which the pair differs most.
    // With MergeAdaption::Differing only when the pair really differs in it.
    const std::size_t attribute = mostDifferentAttribute(keep, absorb);
    if (options.merge_adaption == MergeAdaption::Always ||
        pairValues(keep, absorb)[attribute] <= 0.0) {
      adaptWeights(attribute, WeightCause::Merge, keep, absorb, summary);
    }
    mergeInto(keep, absorb);
    ++summary.merges;
  }
  for (std::size_t s : dirty) is_dirty[s] = 0;
  dirty.clear();
  weights_changed = false;
}

}  // namespace hybridcat::knowledge
