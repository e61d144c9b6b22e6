#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/weights.h"
#include "similarity_cache.h"

namespace hybridcat::knowledge {

inline constexpr std::size_t kNoSlot = std::numeric_limits<std::size_t>::max();
/// Memory for the rows of similarities (detail::SimilarityCache): every row is kept up to 2,048
/// categories of up to three features, fewer beyond (512 of 10,000); where the hypotheses are
/// scored, whose seven kernels per pair the rows keep too, up to 1,489 (186 of 10,000).
inline constexpr std::size_t kSimilarityCacheBytes = std::size_t{256} << 20;

/// The learner's state. Categories live in slots (reused after a merge or removal); ids map to
/// slots through slot_of_id.
struct Learner::Impl {
  Impl(Schema schema_in, ActionSet actions_in, LearnerOptions options_in, std::uint64_t seed);

  // --- configuration ---
  Schema schema;
  ActionSet actions;
  LearnerOptions options;

  /// The options a volatile world changes (volatility = relearn, docs/algorithm.md D43): read
  /// these, not `options`, for the four of them.
  struct Plasticity {
    double theta_mc = 0.0;
    double delta_aw = 0.0;
    double theta_wc = 1.0;
    WeightEvidence weight_evidence = WeightEvidence::PaperCases;
  };
  Plasticity plasticity;
  /// Sets `plasticity` from the options and the world changes noticed so far.
  void updatePlasticity();

  // --- knowledge ---
  Rng rng;
  std::uint64_t world_changes = 0;  // noticed so far
  // With lapses = doubt (D51): positive and negative rewards heard, and doubted ones that the
  // next reward of their category and action showed to be lapses.
  std::uint64_t rewards_heard = 0;
  std::uint64_t lapses_seen = 0;
  /// The share of the rewards heard that were lapses, as far as the learner has seen.
  double lapseRate() const;
  /// With volatile_hazard: the log odds of a volatile world against a stable one (D50), frozen
  /// once above 0.
  double volatility_evidence = 0.0;
  /// Weighs one more object, or with `changed` a noticed change, into volatility_evidence.
  void weighVolatility(bool changed);
  bool weighs_volatility = false;  // volatility = relearn, volatile_hazard > change_hazard
  double volatility_per_object = 0.0, volatility_per_change = 0.0;  // log likelihood ratios
  Weights weights;
  std::uint64_t step = 0;
  CategoryId next_id = 1;
  std::vector<Category> slots;
  std::vector<char> alive;
  std::vector<std::size_t> free_slots;
  std::vector<std::size_t> slot_of_id;  // indexed by id; kNoSlot once gone
  // The live slots, oldest category first. Sums over the categories run in this order, so a
  // restored learner, whose slots are laid out afresh, rounds them exactly as the original.
  std::vector<std::size_t> by_age;
  // Per pair the attributes' similarities and, where the hypotheses are scored, the witness
  // kernel of each hypothesis after them. Filled by const readers too: a learner is used by one
  // thread at a time.
  std::size_t cached_kernels = 0;  // the hypotheses where they are scored, else 0
  mutable detail::SimilarityCache cache;

  // --- what the next merge check must look at ---
  std::vector<std::size_t> dirty;
  std::vector<char> is_dirty;
  bool weights_changed = false;

  // --- the decision awaiting its reward ---
  bool has_pending = false;
  Decision pending;
  std::vector<std::size_t> pending_vectors;  // per feature: vector the object was counted in
  // Set by doubtsReward() where the reward being applied took another kind's doubt over (D64).
  bool doubt_taken_over = false;
  // Scratch for the fit test, so that a step allocates nothing.
  mutable std::vector<std::uint32_t> fit_vectors;
  // leadingExperiences() of a pair: for computePair(), and for mergeable(), which calls it.
  mutable std::vector<Experience> leading_a, leading_b, merging_a, merging_b;
  // Per slot, 1 where the category is not content with a positive experience, so that its
  // leadingExperiences() differ from its experiences; kept by recomputeRow() (updateContent()),
  // which every change of experiences or estimates is followed by, so that computePair() reads
  // one flag per category instead of its experiences.
  std::vector<char> not_content;
  /// Per slot, the smallest box that holds every interval vector of its category: the lower
  /// bounds of every characteristic, then the upper ones. An object outside it fits none of the
  /// category's vectors, which the fit test sees in one contiguous read (updateFitBox()).
  std::vector<double> fit_boxes;
  /// Per slot and feature, 1 where the category has a single vector there: its box is then
  /// that vector, and computePair() reads the feature's similarity from the boxes.
  std::vector<char> single_vector;
  std::vector<double> pending_values;

  // --- reporting and scratch space ---
  std::vector<Event> events;
  std::function<void(const Event&)> listener;
  std::vector<std::pair<double, std::size_t>> ranking;
  std::vector<double> votes;            // evidence-vote: score per action
  std::vector<double> tie_predictions;  // untried_ties = hypotheses: per tied action
  std::vector<std::pair<double, std::size_t>> best_voter;  // per action: heaviest positive vote
  // The last tallyVotes() compared by the object (D58), per feature its point vector.
  bool vote_by_object = false;
  std::vector<std::vector<IntervalVector>> object_points;

  // learner.cpp: perception and action selection
  std::size_t slotOf(CategoryId id) const;
  std::size_t attributeCount() const { return weights.size(); }
  double combined(std::size_t s, std::size_t t) const;
  /// untried_analogy = object (D58): whether the votes for slot's action compare the others
  /// with the object just perceived rather than with the category, which has no experience.
  bool votesByObject(std::size_t slot) const;
  /// combined() of the object just perceived (object_points, which tallyVotes() fills, as a
  /// category of its own with slot's experiences) and slot t.
  double objectSimilarity(std::size_t slot, std::size_t t) const;
  /// The per-attribute similarities of slots s and t (s != t), from s's cached row or a row
  /// computed now; valid until the cache next changes.
  std::span<const double> pairValues(std::size_t s, std::size_t t) const;
  /// Where the hypotheses are scored: per hypothesis, witnessKernel() of the mean similarity of
  /// slots s and t in its features, cached with pairValues().
  std::span<const double> pairKernels(std::size_t s, std::size_t t) const;
  /// Computes the per-attribute similarities of slots s and t into `out`, and the hypotheses'
  /// kernels of the pair into `kernels`.
  void computePair(std::size_t s, std::size_t t, double* out, double* kernels) const;
  /// Slot s's row of the cache, filled now if it was not cached.
  double* cachedRow(std::size_t s) const;
  /// Computes slot s's similarities to every living slot into `row`.
  void fillRow(std::size_t s, double* row) const;
  void emit(const Event& event);
  void markDirty(std::size_t slot);
  std::size_t findFittingSlot(std::span<const double> values) const;
  /// Recomputes slot's fit box from its category; whatever changes a category's vectors
  /// recomputes its similarities too, and so calls this through recomputeRow().
  void updateFitBox(std::size_t slot);
  bool outsideFitBox(std::size_t slot, std::span<const double> values) const;
  std::size_t findFittingSlot(std::span<const double> values, bool any_combination) const;
  void countObject(std::size_t slot, std::span<const double> values);
  std::size_t createCategory(std::span<const double> values);
  // A category of the one object, with its joint where fit_test keeps joints.
  Category categoryOf(CategoryId id, std::span<const double> values) const;
  void removeSlot(std::size_t slot);
  /// The category in `slot` changed (or is new): its row, when cached, and every cached row's
  /// similarity to it are computed anew.
  void recomputeRow(std::size_t slot);
  std::pair<std::size_t, double> mostSimilar(std::size_t slot) const;
  void selectAction(std::size_t slot, Decision& decision);
  ActionId randomAction(std::size_t slot, bool avoid_negative, bool& found);
  ActionId unclaimedAction(std::size_t slot, bool& found);
  /// Rule 2 as analogy_rule = evidence-vote; false when no action scores above 0.
  bool voteForAction(std::size_t slot, Decision& decision);
  /// The evidence vote's score per action (into `votes`) and its heaviest positive voters.
  void tallyVotes(std::size_t slot);
  /// Rule 3 as untried_choice = least-failed; `found` is false when every action failed.
  ActionId bestVotedUntried(std::size_t slot, bool& found);
  /// Whether a category other than `slot` has a positive experience with the action.
  bool claimedByOthers(std::size_t slot, ActionId action) const;
  /// A uniformly drawn action among those `eligible` accepts; `found` is false when none is.
  template <typename Eligible>
  ActionId uniformAction(Eligible eligible, bool& found) {
    std::uint64_t candidates = 0;
    for (ActionId a = 0; a < actions.size(); ++a)
      if (eligible(a)) ++candidates;
    found = candidates > 0;
    if (!found) return 0;
    std::uint64_t pick = rng.uniformIndex(candidates);
    for (ActionId a = 0; a < actions.size(); ++a) {
      if (eligible(a) && pick-- == 0) return a;
    }
    return 0;
  }

  // learner_change_evidence.cpp: change_detection = surprise
  double change_evidence = 0.0;  // log odds that the world changed since the last change
  // With repeated_surprise = once: the category whose surprise the evidence last heard, while
  // there is evidence (D61).
  CategoryId last_surprised = kNoCategory;
  /// How much a witness at this similarity to the object says, in (0, 1].
  static double witnessKernel(double similarity);
  /// The probability of an outcome that witnesses saying `agree` of `total` give it, from the
  /// count `prior` on it (witnessPrior()).
  static double predictionOf(double agree, double total, double prior);
  /// What the witnesses' count starts from for an `outcome` (+1, -1), as witness_prior says.
  double witnessPrior(int outcome) const;
  /// The probability of an `outcome` (+1, -1) had the world changed (change_alternative).
  double changedWorldChance(int outcome) const;
  /// +1 or -1: what `t`'s experience says about `action`; 0 when it says nothing.
  int witnessOutcome(std::size_t t, ActionId action) const;
  /// Weighs the reward as evidence of a world change; true once the evidence suffices.
  /// With change_attention = hypotheses it reads witnessHypotheses()'s figures of the reward.
  bool detectsChange(std::size_t slot, ActionId action, Experience received);
  /// Adds a reward of `outcome` (+1, -1) that the witnesses gave `prediction` to the change
  /// evidence; true once the evidence suffices.
  bool believesChange(double prediction, int outcome, CategoryId surprised);

  // learner_hypotheses.cpp: weight_evidence, change_attention and untried_ties = hypotheses
  std::vector<std::uint64_t> hypothesis_masks;               // the features each one says decide
  std::vector<std::vector<std::size_t>> hypothesis_members;  // the same, as feature indices
  std::vector<std::size_t> single_hypothesis;  // per feature, the hypothesis of it alone
  std::vector<double> hypothesis_scores;       // each one's log-likelihood of the rewards
  // Per hypothesis, the say of the witnesses that agree with the reward and of them all
  // (witnessHypotheses() fills them for the reward under way); scratch besides.
  std::vector<double> witness_agree, witness_total, feature_belief;
  double witnessed_prior = 0.5;  // witnessPrior() of the outcome witness_agree agrees with
  void initHypotheses();
  /// How many hypotheses a learner of `features` features weighs.
  static std::size_t hypothesisCount(std::size_t features);
  /// Whether the rewards score the hypotheses (either option reads them).
  static bool scoresHypotheses(const LearnerOptions& chosen);
  /// What the categories say about an `outcome` (+1, -1) of `action` for the object in `slot`,
  /// under each hypothesis: witness_agree and witness_total.
  void witnessHypotheses(std::size_t slot, ActionId action, int outcome);
  /// The probability of the witnessed outcome, mixed over the hypotheses by their scores.
  double hypothesesPrediction() const;
  /// The same for a positive reward of `action` for the object in `slot` (untried_ties).
  double hypothesesPositive(std::size_t slot, ActionId action);
  /// Adds the witnessed reward to every hypothesis's score and, with weight_evidence =
  /// hypotheses, shares the feature weights by the belief.
  void scoreHypotheses();

  // learner_lapses.cpp: lapses = doubt (D51)
  /// The joint of `slot` that the pending object was counted in, or nullptr.
  JointVector* objectJoint(std::size_t slot);
  /// Settles a doubt the category holds about `action` (a lapse when `received` agrees with
  /// the experience), then whether `received` is to be doubted itself; with doubt_settled_by
  /// = same-kind a contradiction by another kind instead takes the doubt over (D64, and
  /// doubt_taken_over is set).
  bool doubtsReward(std::size_t slot, ActionId action, Experience received);
  /// D64: whether the pending object, of another kind than the doubted reward's and one that
  /// confirmed the experience, takes over the doubt of `slot` about `action`.
  bool takesDoubtOver(std::size_t slot, ActionId action);
  /// Holds the pending object's reward for `action` as a possible lapse of its category and,
  /// with doubt_settled_by = same-kind, of its kind.
  void holdDoubt(std::size_t slot, ActionId action);
  /// The doubt about `action` is settled: no kind holds it any more.
  static void settleDoubt(Category& category, ActionId action);
  /// `joint` no longer holds a doubt about `action`.
  static void dropDoubt(JointVector& joint, ActionId action);
  /// failed_retry = record (D65): the reward just applied overturned a positive experience of
  /// `slot` that the object's kind had been rewarded for, and the kind keeps that it had;
  /// dropOverturned() forgets it.
  void recordOverturn(std::size_t slot, ActionId action);
  static void dropOverturned(JointVector& joint, ActionId action);
  /// Counts `received` as a confirmation of the category's experience when it is the kept one
  /// (a new experience starts the count at 1), for the category and the object's joint.
  void recordAgreement(std::size_t slot,
                       ActionId action,
                       Experience received,
                       const RewardSummary& summary);
  /// A category whose experiences were forgotten: no confirmation or doubt of them is left.
  static void forgetAgreement(Category& category);
  /// With every action failed, one of those whose failure was confirmed least often.
  ActionId leastFailedAction(std::size_t slot, bool& found);
  /// failed_retry = likelier (D63): sets `decision` to a failed action and returns true where
  /// a lapse explains its failures better than any untried action is right.
  bool retriesFailed(std::size_t slot, Decision& decision);

  // learner_grades.cpp: graded rewards, reward_values = estimate (D53)
  /// Every experience of `category` forgotten, and the rewards counted for them.
  static void clearExperiences(Category& category);
  /// Counts a reward of `value` with `action` into the category's estimate where the
  /// experience has the reward's sign (`set_anew`: the reward has just set it).
  void countRewardValue(std::size_t slot, ActionId action, double value, bool set_anew);
  /// The experiences the category is compared and merged by: its own, except that with
  /// reward_values = estimate a positive one it is not content with counts as untried (a
  /// second-best action is not what the category is). `scratch` holds them when they differ.
  std::span<const Experience> leadingExperiences(const Category& category,
                                                 std::vector<Experience>& scratch) const;
  /// Whether the category's positive experience with `action` is as good as a reward says
  /// (within better_margin of 1, or reward_values = sign): only such an experience is lent.
  bool contentWith(const Category& category, ActionId action) const {
    return options.reward_values != RewardValues::Estimate ||
           !(category.estimate(action) < 1.0 - options.better_margin);
  }
  /// Sets not_content[slot] from the category's experiences and estimates (always 0 with
  /// reward_values = sign, where contentWith() holds for every experience).
  void updateContent(std::size_t slot);
  /// Whether both categories found `action` good, one by more than better_margin better.
  bool differInDegree(const Category& a, const Category& b, ActionId action) const;
  /// The estimates of `kept` and `gone` for action a, pooled into `kept` as one mean.
  static void poolEstimates(Category& kept, const Category& gone, ActionId a);
  /// Whether the category's best action (`best`) was rewarded so far below the best reward
  /// given that the actions it has not tried are worth a try.
  bool seeksBetter(const Category& category, ActionId best) const;
  /// An action the category has not tried: the one a most similar category found good, else a
  /// uniformly drawn one; false when it has tried every action.
  bool tryBetterAction(std::size_t slot, Decision& decision);

  // learner_decay.cpp: decay = unseen (D52)
  /// Marks `category` as seen at this step (its first object too, where it had none).
  void noteSeen(Category& category) const;
  /// Whether `category` has been unseen for longer than its own rate of objects makes likely,
  /// its first object counting as one gap of `prior_gap` steps, at log odds `allowed`.
  bool unseenTooLong(const Category& category, double prior_gap, double allowed) const;
  /// Removes every category unseen too long, with a Faded and a Removed event each; returns
  /// how many.
  std::size_t fadeUnseen();

  // learner_reward.cpp: rewards, splits, merges and weights
  RewardSummary applyReward(const Decision& decision, double value);
  bool holdsOnlyPending(std::size_t slot) const;
  /// Whether a contradicted category of one repeated object marks a world change by itself
  /// (identical_change = world, or no change detector to judge instead).
  bool declaresWorldChange() const {
    return options.identical_change == IdenticalChange::World ||
           options.change_detection != ChangeDetection::Surprise;
  }
  /// world_change = forget-all: every category but `slot` forgets its experiences; `witness`
  /// is the category whose contradicted experience showed the change.
  void forgetOtherExperiences(std::size_t slot, std::size_t witness);
  /// The category whose positive experience the decision borrowed (rule 2) at a similarity of
  /// at least theta_wc, when `received` contradicts it and world_change = forget-all; else
  /// kNoSlot.
  std::size_t contradictedLender(const Decision& decision, Experience received) const;
  /// weight_evidence = every-witness: the weight moves the reward's witnesses justify.
  void weighWitnesses(std::size_t slot,
                      ActionId action,
                      Experience received,
                      RewardSummary& summary);
  std::size_t splitObjectOff(std::size_t slot, ActionId action, Reward reward);
  // Takes `count` objects that showed `vectors` (one index per feature) out of the category:
  // from those vectors, from their joint, and the vectors and joints left empty.
  void takeObjects(Category& category,
                   std::span<const std::size_t> vectors,
                   std::int64_t count) const;
  /// Contradiction::OverwriteRepeated: the part of `slot` held by the object's vectors moves
  /// to a new category that has only the received experience (or, when that part is all of
  /// it, the category itself relearns); returns the slot now holding the object.
  std::size_t relearnPartOf(std::size_t slot,
                            ActionId action,
                            Experience received,
                            RewardSummary& summary);
  void adaptWeights(std::size_t attribute,
                    WeightCause cause,
                    std::size_t s,
                    std::size_t t,
                    RewardSummary& summary);
  std::size_t mostResponsibleAttribute(std::size_t s, std::size_t t) const;
  std::size_t mostDifferentAttribute(std::size_t s, std::size_t t) const;
  bool mergeable(std::size_t s, std::size_t t) const;
  /// implied_positive = conflicts (D58): whether the experiences a and b, each with the one
  /// action left untried where every other failed taken as good, contradict each other.
  bool impliedConflict(std::span<const Experience> a, std::span<const Experience> b) const;
  /// The weighted similarity of the features alone, without experience, in [-1, 1].
  double featureOnlySimilarity(std::size_t s, std::size_t t) const;
  /// The highest featureOnlySimilarity() of slot s to any other category.
  double mostAlikeInFeatures(std::size_t s) const;
  std::pair<std::size_t, std::size_t> mergeCandidate() const;
  /// Whether both categories have a positive experience of one action that the rewards
  /// confirmed merge_confirmations times in each (D54).
  bool confirmedAlike(std::size_t s, std::size_t t) const;
  void mergeInto(std::size_t keep, std::size_t absorb);
  std::vector<std::uint32_t> mergeFeatureVectors(std::vector<IntervalVector>& vectors) const;
  void runMergeLoop(RewardSummary& summary);
};

}  // namespace hybridcat::knowledge
