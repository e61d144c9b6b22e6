#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/error.h"
#include "hybridcat/core/result.h"

namespace hybridcat::knowledge {

/// Which category an object goes to when it fits more than one. The paper is silent
/// (docs/algorithm.md, "Several fitting categories").
enum class FitTieRule {
  MostSpecific,  ///< The category whose containing interval vectors are narrowest.
  MostObjects,   ///< The category holding the most objects.
  Newest,        ///< The most recently created category (e.g. the one split off last).
};

/// How two categories that both failed with the same action count in sigma_e
/// (docs/algorithm.md, "Experience similarity").
enum class SharedNegative {
  Agreement,   ///< +1, like any shared reward.
  NoEvidence,  ///< Ignored: two failures say nothing about what the categories share.
};

/// Whether a category positive on one action and another positive on a different action
/// (and untried on the first) count as disagreeing in sigma_e.
enum class DistinctPositives {
  Ignore,        ///< Only actions both categories have tried count.
  Disagreement,  ///< Each such action counts -1.
};

/// What a merge does with an action one category found positive and the other negative.
enum class MergeConflict {
  KeepLarger,      ///< Merge anyway; the category with more objects keeps its experience.
  Refuse,          ///< Such a pair is never merged, whatever its similarity.
  RefuseDistinct,  ///< Neither is a pair positive on different actions: merged, the category
                   ///< would hold two positive actions, and rule 1 takes the first.
};

/// How rule 3 picks among the actions that have not failed with the category.
enum class UntriedChoice {
  Uniform,         ///< uniformly, as the paper says
  UnclaimedFirst,  ///< uniformly among those no other category has a positive experience
                   ///< with, if any: an object unlike every known category (no analogy) is
                   ///< more likely to need an action no known category needs
  LeastFailed,     ///< as unclaimed-first, but among the unclaimed actions (or among all,
                   ///< when every action is claimed) those the categories alike to the object
                   ///< failed with least: the evidence vote's highest score (D31). An object
                   ///< too unlike the known categories for an analogy still shows which
                   ///< actions they ruled out (D40)
  EvidenceFirst,   ///< the least failed among all those actions, an unclaimed one only among
                   ///< the equally failed: what alike categories failed with outweighs the
                   ///< guess that an unlike object needs an action no one needs (D44)
};

/// With untried_choice = least-failed: how rule 3 chooses among equally failed actions once
/// every action is claimed by some category (docs/algorithm.md, D48).
enum class UntriedTies {
  Uniform,     ///< uniformly
  Hypotheses,  ///< those to which the hypotheses about which features decide (D36, scored as
               ///< D46 scores them) give the highest probability of a positive reward, mixed
               ///< over the hypotheses by their scores: the categories alike to the object in
               ///< some set of features still say where it goes when none is alike in all
};

/// With lapses = doubt: how rule 3 chooses among the least often confirmed failures once every
/// action has failed with the category (docs/algorithm.md, D51, D56).
enum class FailedTies {
  Uniform,     ///< uniformly
  Hypotheses,  ///< as untried_ties = hypotheses chooses among untried actions (D48): the action
               ///< the categories alike to the object in some set of features say is right
};

/// Whether rule 3 may try a failed action again while others are untried (docs/algorithm.md,
/// D63).
enum class FailedRetry {
  Last,      ///< every action not failed first, as the paper's rule 3 says
  Likelier,  ///< once the supervisor has been seen to lapse, a failed action is retried first
             ///< where the categories alike to the object predict it so surely that a lapse
             ///< (at the rate seen, once per failure) is likelier than the untried actions
  Record,    ///< as likelier, the failures weighed against the rewards that had confirmed the
             ///< action for the object's kind before the first of them (D65): a kind rewarded
             ///< once and then failed once is as likely right as untried
};

/// What a positive reward against a kept negative (or the reverse) does.
enum class Contradiction {
  Split,               ///< split the object off into a new category, as the paper says
  OverwriteIdentical,  ///< when the category holds nothing but this very object (every
                       ///< feature one point vector equal to it), the object cannot "not fit":
                       ///< the world changed, so the new reward replaces the kept one; split
                       ///< otherwise
  OverwriteRepeated,   ///< as OverwriteIdentical; and when the category's experience with the
                       ///< action was already contradicted once since it was last confirmed,
                       ///< the supervisor now wants another action for what the category holds:
                       ///< the category relearns (its experiences are replaced by the new
                       ///< reward) instead of splitting again; the other categories keep theirs
};

/// Whether a supervisor's reward may be a lapse (docs/algorithm.md, D51).
enum class Lapses {
  Believe,  ///< every reward is what the supervisor wants, as the paper takes it
  Doubt,    ///< a reward against an experience that the object's own part of its category has
            ///< confirmed is held for one more reward of that category and action: confirmed
            ///< again, it was a lapse and changes nothing; contradicted again, it counts. The
            ///< lapses seen so far temper how surprising a reward is (change_detection =
            ///< surprise), a once-rewarded identical object contradicted is relearned without
            ///< declaring the world changed, and with every action failed the least often
            ///< failed is retried
};

/// Whether categories that are no longer seen fade (docs/algorithm.md, D52).
enum class Decay {
  Off,     ///< a category stays for ever, as in the paper
  Unseen,  ///< a category unseen for longer than its own rate of objects makes likely (at the
           ///< odds decay_risk) is removed with its experiences
};

/// What a graded reward (a number in [-1, 1]) leaves in an experience (docs/algorithm.md, D53).
enum class RewardValues {
  Sign,      ///< only its sign: positive, negative or neutral, as the paper's rewards are
  Estimate,  ///< its sign, and per category and action the mean of the rewards since the sign was
             ///< set, with their count: rule 1 takes the best of the positive actions, analogies
             ///< lend it and votes weigh by it, and a category whose best is rewarded well below
             ///< 1, the best a reward says (better_margin), tries the actions it has not tried
};

/// What the other categories make of a world change: a contradiction on a category that holds
/// nothing but the very object (Contradiction::OverwriteIdentical), i.e. the supervisor now
/// wants another action for exactly what was rewarded before.
enum class WorldChange {
  KeepOthers,  ///< only that category's experiences are replaced
  ForgetAll,   ///< every category forgets its experiences: they were learned under the old
               ///< rule, and acting on them is how perseveration arises; what the categories
               ///< learn anew is shared through analogy
};

/// What marks a world change besides the contradiction on the very object (and, with
/// theta_wc < 1, on the category an analogy borrowed from).
enum class ChangeDetection {
  Contradiction,  ///< nothing else (D23, D27)
  Surprise,       ///< also rewards that the categories alike to the object, weighed by how
                  ///< alike they are and how many objects they hold, predicted wrongly: once
                  ///< their evidence for a change reaches the odds change_hazard sets, the
                  ///< world changed (docs/algorithm.md, D37)
};

/// With change_detection = surprise: how alike a witness is to the object when it predicts the
/// object's reward (docs/algorithm.md, D46).
enum class ChangeAttention {
  Weights,     ///< in the learner's weighted features (D37): a witness alike to the object in
               ///< only the one feature that decides says almost nothing until the slow
               ///< weights have learned that it decides
  Hypotheses,  ///< in each set of features that might decide, each set predicting as well as it
               ///< predicted the rewards so far (the posterior mixture over the sets, scored as
               ///< weight_evidence = hypotheses scores them); the weights stay the paper's
};

/// With change_detection = surprise: what the reward would have been had the world changed,
/// against which the witnesses' prediction is weighed (docs/algorithm.md, D47).
enum class ChangeAlternative {
  EvenOdds,        ///< either reward as likely (D37)
  OneRightAction,  ///< one action right for the object, any of them as likely: a positive
                   ///< reward 1 / |actions|, a negative one the rest, so that a guess's failure
                   ///< which the old rule foresaw does not count as evidence against a change
};

/// With change_detection = surprise: what the witnesses predict before any of them has said
/// anything, the half count their prediction starts from (docs/algorithm.md, D49).
enum class WitnessPrior {
  Even,         ///< either reward as likely (D37): with change_alternative = one-right-action
                ///< every failure that no category foretold then counts as evidence of a change
  Alternative,  ///< as change_alternative takes a changed world to make it: where no category
                ///< has anything to say, the reward is as likely either way, and no evidence
};

/// What a world change (see WorldChange) does to the categories themselves.
enum class WorldChangeCategories {
  Keep,     ///< they stay, without their experiences: how they grouped the objects remains
  Restart,  ///< they go: they grouped the objects by what the old rule rewarded alike, and
            ///< grouped so they keep acting alike; the object starts the graph anew (D38)
};

/// What a contradicted category of one repeated object says (docs/algorithm.md, D25, D55); with
/// change_detection = surprise.
enum class IdenticalChange {
  World,     ///< the world changed: every category forgets what it learned (D25), unless a
             ///< lapse may explain it (D51: only the reward that set the experience stood for it)
  Category,  ///< the object's own rule changed, or a reward was a slip: its category relearns,
             ///< and whether the world changed is the change detector's to judge, from the
             ///< evidence of every category alike to the object
};

/// How often the change detector hears one category's surprise (docs/algorithm.md, D61).
enum class RepeatedSurprise {
  Counts,  ///< every surprising reward adds to the evidence that the world changed (D37)
  Once,    ///< once the supervisor has been seen to lapse (lapses = doubt), a category's
           ///< surprise adds once until another category is surprised or the evidence falls
           ///< back to none: at a change of the rules several categories are surprised, where
           ///< one category's unlucky rewards stay in one place
};

/// What the change detector hears of a reward that lapses = doubt holds as a possible lapse
/// (docs/algorithm.md, D62).
enum class DoubtedSurprise {
  Counts,    ///< its surprise adds to the evidence at once, as any reward's does (D51)
  Withheld,  ///< once the supervisor has been seen to lapse, nothing until the next reward of
             ///< the category and action upholds it: a lapse the next reward undoes never
             ///< spoke of a change, where a change of the rules contradicts again
};

/// Which reward settles a reward that lapses = doubt holds as a possible lapse
/// (docs/algorithm.md, D64).
enum class DoubtSettledBy {
  NextReward,  ///< the next reward of the category and action, whatever object it was for (D51)
  SameKind,    ///< once the supervisor has been seen to lapse, the next of an object of the
               ///< doubted one's kind (its joint); a contradiction by another kind that
               ///< confirmed the experience takes the doubt over and is heard by the change
               ///< detector, so that the kinds' contradictions add up as at a change of the rule
};

/// Which category a category may join by its features alone, without a positive action the
/// two share (merge_evidence = shared-positive; docs/algorithm.md, D60).
enum class FeatureMerge {
  Alike,    ///< any whose features are alike to it by theta_mn
  Nearest,  ///< only the one most alike to it of all: an object that failed where it looked
            ///< most at home is not taken in by the next most alike category instead
};

/// Whether a category that has no experience yet takes part in merges (docs/algorithm.md, D57).
/// In one task a category has one from its first reward on; a task that started from another's
/// categories (knowledge::transferredState()) holds many without, as does a graph kept through
/// a world change with world_change_categories = keep.
enum class UntriedMerge {
  Similarity,  ///< like any pair, by similarity alone: the paper, where every category has one
  Wait,        ///< only once it has one: nothing in this task says it calls for the action of
               ///< a category it resembles, and merged on resemblance the two act alike at once
};

/// What a category that has no experience yet is compared by when the categories alike to it
/// vote for its action (docs/algorithm.md, D58). In one task such a category holds the one
/// object it was just founded for, so both readings agree, but after a world change that
/// forgets every experience and keeps the categories (world_change_categories = keep); a
/// category copied from another task (knowledge::transferredState()) holds that task's objects,
/// its intervals as wide as they were.
enum class UntriedAnalogy {
  Category,  ///< its intervals, as any category: the paper, which knows one task
  Object,    ///< the object it was just given: nothing this task rewarded stands behind the
             ///< intervals yet, and wide intervals look alike to many another kind
};

/// Whether the merge check counts an action a category has not tried as good where every other
/// action failed with it (docs/algorithm.md, D58).
enum class ImpliedPositive {
  Off,        ///< only rewarded experiences: the paper
  Conflicts,  ///< the one action left untried is the category's, so that two categories whose
              ///< failures point to different actions (with two actions: one failed to hand an
              ///< object over, the other to leave it) do not merge however alike they look
};

/// Which pairs of categories the merge check looks at after a reward (paper: Reward Processing
/// and Knowledge Generalization).
enum class MergeCheck {
  AllPairs,  ///< every pair, whenever the weights moved: "as long as object categories exist
             ///< whose similarity is greater than or equal to theta_mc, these are merged"
  Touched,   ///< only pairs with a category the step created or changed; a pair that a weight
             ///< change alone lifted to theta_mc merges once one of them is touched (D39)
  Bounded,   ///< all-pairs while the graph holds at most kMergeCheckAllPairsUpTo categories,
             ///< touched beyond, so that a step's cost grows linearly with the categories
};

/// Which pairs may merge, by how many features they differ in (paper: Reward Processing and
/// Knowledge Generalization). A category keeps, per feature, a set of interval vectors, and an
/// object fits it when each of its features fits one of them, so a merged category admits every
/// combination of its parts' vectors.
enum class MergeSpan {
  AnyFeatures,  ///< any pair that reaches theta_mc, as the paper says
  OneFeature,   ///< not a pair that differs (per-feature similarity <= 0) in two features or
                ///< more: merged, it would admit objects that neither held (a red apple and a
                ///< green block merged admit red blocks), and a rule that crosses two features
                ///< ("red and round") could no longer be kept apart (D41)
};

/// Which objects a category admits (paper: Knowledge Management Algorithm).
enum class FitTest {
  PerFeature,  ///< those whose every feature lies in one of its vectors of that feature, as
               ///< the paper says: a merged category admits every combination of its parts'
               ///< vectors
  Joint,       ///< those that fit one combination of vectors its objects showed together: a
               ///< red apple and a green block merged admit neither a red block nor a green
               ///< apple, so a rule that crosses two features can be kept (D45)
  JointFirst,  ///< joint where any category admits the object so; where none does, the
               ///< paper's test, and the category learns the object's combination (D45)
};

/// What the learner makes of a world whose rules have changed more than once (paper: Wisconsin
/// Card Sorting Test; docs/algorithm.md, D43).
enum class Volatility {
  Ignore,   ///< nothing: its options stay as configured, however often the world changes
  Relearn,  ///< once volatile_after world changes have been noticed, it acts as `relearning`
            ///< does: no category merges (theta_mc = 1), every category that tried the
            ///< rewarded action steers the weights (weight_evidence = every-witness) by at
            ///< least 0.3 (delta_aw), and a failed analogy from a category at least 0.3 similar
            ///< is a world change (theta_wc): rules that keep changing make a merge stale
            ///< before it pays, and which feature decides must be learned anew each time
};

/// With merge_check = bounded: the largest graph whose every pair is checked after a weight
/// change (its pairs cost at most 64 times its categories).
inline constexpr std::size_t kMergeCheckAllPairsUpTo = 129;

/// What a world change (see WorldChange) does to the feature weights.
enum class WorldChangeWeights {
  Keep,      ///< they stay: the feature that decided the old rule keeps deciding analogies
  Equalize,  ///< every feature gets the mean feature weight (the experience weight stays):
             ///< what the weights learned about the old rule is as stale as the experiences
};

/// Which categories a reward lets adapt the weights (paper: Dynamic Weight Adaption).
enum class WeightEvidence {
  PaperCases,    ///< only the pairs of the paper's three cases (a merge, a split, a first
                 ///< experience contradicting the most similar category's)
  EveryWitness,  ///< also every other category that has tried the rewarded action: when both
                 ///< found it positive, each feature in which they differ is lowered; when one
                 ///< found it positive and the other negative, each feature they share is.
                 ///< These moves stay among the features: a witness says nothing about the
                 ///< experience weight.
  Hypotheses,    ///< the feature weights are the belief, over every set of features, that the
                 ///< action depends on that set: each reward scores each set by how well the
                 ///< categories alike in it predicted the reward (docs/algorithm.md, D36)
};

/// Which categories rule 2 may borrow an action from.
enum class AnalogyFrom {
  Positive,     ///< normalised similarity > 0, as the paper says
  NonNegative,  ///< >= 0: at the initial weights an object that shares all but one feature
                ///< with a category scores exactly 0 (e.g. a green block against red blocks)
};

/// When a merge adapts the weights (paper: Dynamic Weight Adaption, case 1).
enum class MergeAdaption {
  Always,     ///< every merge lowers the attribute in which the pair differs most
  Differing,  ///< only when the pair really differs in it (its similarity is <= 0); two
              ///< near-identical objects merging say nothing about which attribute matters
};

/// How equation 2 scores a category's interval vector against another category's vectors.
enum class FeatureSimilarity {
  Paper,            ///< max over partners of (1 - Delta) P(c_j) P(c_k), summed, as the paper
                    ///< writes: a category of n equally likely vectors scores at most 1/n
                    ///< against an object matching one of them exactly
  ExpectedNearest,  ///< sum of P(c_j) max over partners of (1 - Delta): how similar a member of
                    ///< one category is, on average, to its nearest vector of the other
  Expected,         ///< sum over all pairs of P(c_j) P(c_k) (1 - Delta): how similar a member
                    ///< of one category is, on average, to a member of the other; a feature in
                    ///< which a category varies counts less, while vectors that noise split
                    ///< apart still count as alike
  NearestSpread,    ///< expected-nearest, times sqrt((1 - spread_a) (1 - spread_b)), where a
                    ///< category's spread in the feature is the mean distance between two of its
                    ///< members' vectors over 2: a feature in which a category's members differ
                    ///< (red and green apples) says less about it, as the paper's P(c_j) P(c_k)
                    ///< says of n distinct vectors, while vectors a little apart (noise) keep
                    ///< nearly their full say (D42)
};

/// What a merge needs besides theta_mc (paper: Reward Processing and Knowledge
/// Generalization).
enum class MergeEvidence {
  Similarity,      ///< nothing: the similarity alone, as the paper says
  SharedPositive,  ///< both categories found the same action positive; a category without
                   ///< any positive action (its objects only failed) joins another only when
                   ///< the features alone are theta_mn alike: features alone, or shared
                   ///< failures, do not show that two categories call for one action
  SamePositives,   ///< a category with a positive action merges only with one sharing it, and
                   ///< one without any only with another without: a failed object never joins
                   ///< the category whose action it failed with, nor one it has no evidence for
  OnePositive,     ///< at least one of the two has a positive action: two categories that
                   ///< only failed resemble each other in features alone, and merged they pool
                   ///< objects of different classes into one category that fails at everything
};

/// How rule 2 borrows an action from similar categories.
enum class AnalogyRule {
  MostSimilarLender,  ///< the first positive action of the most similar category that has one,
                      ///< unless it failed with this category or the most similar one (paper)
  EvidenceVote,       ///< every similar category votes for its positive actions and against
                      ///< its negative ones, weighted by exp(similarity / analogy_tau); the
                      ///< best-scoring action is taken if its score is positive
};

/// The names of each reading (core/enum_names.h): fromString<FitTieRule>("newest").
const EnumNames<FitTieRule, 3>& enumNames(FitTieRule);
const EnumNames<SharedNegative, 2>& enumNames(SharedNegative);
const EnumNames<DistinctPositives, 2>& enumNames(DistinctPositives);
const EnumNames<UntriedChoice, 4>& enumNames(UntriedChoice);
const EnumNames<UntriedTies, 2>& enumNames(UntriedTies);
const EnumNames<MergeAdaption, 2>& enumNames(MergeAdaption);
const EnumNames<AnalogyFrom, 2>& enumNames(AnalogyFrom);
const EnumNames<Contradiction, 3>& enumNames(Contradiction);
const EnumNames<WorldChange, 2>& enumNames(WorldChange);
const EnumNames<WorldChangeWeights, 2>& enumNames(WorldChangeWeights);
const EnumNames<ChangeDetection, 2>& enumNames(ChangeDetection);
const EnumNames<ChangeAttention, 2>& enumNames(ChangeAttention);
const EnumNames<ChangeAlternative, 2>& enumNames(ChangeAlternative);
const EnumNames<WitnessPrior, 2>& enumNames(WitnessPrior);
const EnumNames<WorldChangeCategories, 2>& enumNames(WorldChangeCategories);
const EnumNames<IdenticalChange, 2>& enumNames(IdenticalChange);
const EnumNames<RepeatedSurprise, 2>& enumNames(RepeatedSurprise);
const EnumNames<DoubtedSurprise, 2>& enumNames(DoubtedSurprise);
const EnumNames<DoubtSettledBy, 2>& enumNames(DoubtSettledBy);
const EnumNames<FeatureMerge, 2>& enumNames(FeatureMerge);
const EnumNames<UntriedMerge, 2>& enumNames(UntriedMerge);
const EnumNames<UntriedAnalogy, 2>& enumNames(UntriedAnalogy);
const EnumNames<ImpliedPositive, 2>& enumNames(ImpliedPositive);
const EnumNames<FailedTies, 2>& enumNames(FailedTies);
const EnumNames<FailedRetry, 3>& enumNames(FailedRetry);
const EnumNames<MergeCheck, 3>& enumNames(MergeCheck);
const EnumNames<MergeSpan, 2>& enumNames(MergeSpan);
const EnumNames<FitTest, 3>& enumNames(FitTest);
const EnumNames<WeightEvidence, 3>& enumNames(WeightEvidence);
const EnumNames<FeatureSimilarity, 4>& enumNames(FeatureSimilarity);
const EnumNames<AnalogyRule, 2>& enumNames(AnalogyRule);
const EnumNames<MergeEvidence, 4>& enumNames(MergeEvidence);
const EnumNames<MergeConflict, 3>& enumNames(MergeConflict);
const EnumNames<Volatility, 2>& enumNames(Volatility);
const EnumNames<Decay, 2>& enumNames(Decay);
const EnumNames<RewardValues, 2>& enumNames(RewardValues);
std::string_view toString(FitTieRule value);
std::string_view toString(AnalogyRule value);
std::string_view toString(FeatureSimilarity value);
std::string_view toString(MergeEvidence value);
std::string_view toString(MergeAdaption value);
std::string_view toString(AnalogyFrom value);
std::string_view toString(Contradiction value);
std::string_view toString(Lapses value);
std::string_view toString(Decay value);
std::string_view toString(RewardValues value);
std::string_view toString(WorldChange value);
std::string_view toString(UntriedChoice value);
std::string_view toString(UntriedTies value);
std::string_view toString(SharedNegative value);
std::string_view toString(DistinctPositives value);
std::string_view toString(MergeConflict value);
std::string_view toString(WeightEvidence value);
std::string_view toString(WorldChangeWeights value);
std::string_view toString(ChangeDetection value);
std::string_view toString(ChangeAttention value);
std::string_view toString(ChangeAlternative value);
std::string_view toString(WitnessPrior value);
std::string_view toString(WorldChangeCategories value);
std::string_view toString(IdenticalChange value);
std::string_view toString(RepeatedSurprise value);
std::string_view toString(DoubtedSurprise value);
std::string_view toString(DoubtSettledBy value);
std::string_view toString(FeatureMerge value);
std::string_view toString(UntriedMerge value);
std::string_view toString(UntriedAnalogy value);
std::string_view toString(ImpliedPositive value);
std::string_view toString(FailedTies value);
std::string_view toString(FailedRetry value);
std::string_view toString(MergeCheck value);
std::string_view toString(MergeSpan value);
std::string_view toString(FitTest value);
std::string_view toString(Volatility value);

/// Everything that shapes a learner's behaviour: the paper's four parameters and the readings
/// of the points the paper leaves open. Field defaults are hybridcat's defaults; see
/// reference() for the paper read literally.
struct LearnerOptions {
  // Exploration (paper: Action selection).
  /// rho_ra: probability of ignoring the selection rules and acting at random, in [0, 1].
  double rho_ra = 0.0;

  // Categories: where an object goes, and when a category's vectors merge (paper: Knowledge
  // Management Algorithm).
  /// theta_mf: two interval vectors of one feature merge during a category merge when their
  /// distance Delta is at most this; in [0, 2] for percentage vectors.
  double theta_mf = 0.3;
  FitTieRule fit_tie = FitTieRule::Newest;
  FitTest fit_test = FitTest::JointFirst;

  // Similarity of two categories (paper: equations 1 and 2).
  FeatureSimilarity feature_similarity = FeatureSimilarity::NearestSpread;

  // Action selection: rules 2 and 3 (paper: Action selection).
  UntriedChoice untried_choice = UntriedChoice::LeastFailed;
  UntriedTies untried_ties = UntriedTies::Hypotheses;
  AnalogyFrom analogy_from = AnalogyFrom::NonNegative;
  AnalogyRule analogy_rule = AnalogyRule::EvidenceVote;
  /// With analogy_rule = evidence-vote: how sharply the vote favours the most similar
  /// categories (a vote weighs exp(similarity / analogy_tau)); > 0.
  double analogy_tau = 0.1;

  // Merging: when two categories become one, and which pairs are checked (paper: Reward
  // Processing and Knowledge Generalization).
  /// theta_mc: two categories merge while their normalised similarity (equation 1 divided by
  /// the sum of the weights, so in [-1, 1]) is at least this; in [-1, 1].
  double theta_mc = 0.3;
  SharedNegative shared_negative = SharedNegative::NoEvidence;
  DistinctPositives distinct_positives = DistinctPositives::Disagreement;
  MergeConflict merge_conflict = MergeConflict::RefuseDistinct;
  MergeEvidence merge_evidence = MergeEvidence::SharedPositive;
  /// With merge_evidence = shared-positive: a category without any positive experience (it
  /// only failed) joins another when the weighted similarity of their features alone, without
  /// experience, is at least this; 1 only when they look the same. In [-1, 1].
  double theta_mn = 0.85;
  MergeCheck merge_check = MergeCheck::Bounded;
  MergeSpan merge_span = MergeSpan::AnyFeatures;
  /// Two categories whose shared positive action was confirmed at least this many times in
  /// each (Category::confirmations, counted with lapses = doubt) merge at any non-negative
  /// similarity, whatever theta_mc below 1: the rewards have shown them to be one kind for
  /// acting (docs/algorithm.md, D54). 0: only theta_mc decides, as in the paper. In [0, 1000].
  double merge_confirmations = 8.0;

  // Weights (paper: Dynamic Weight Adaption).
  /// delta_aw: how much one weight adaption moves, >= 0. Weights start at 1 and sum to the
  /// number of attributes (features plus experience).
  double delta_aw = 0.05;
  MergeAdaption merge_adaption = MergeAdaption::Differing;
  WeightEvidence weight_evidence = WeightEvidence::PaperCases;

  // World changes: a reward against the kept one, what marks the world as changed, and what a
  // change does (docs/algorithm.md, D23-D29, D37, D38, D43, D47). Every option after
  // world_change acts only with world_change = forget-all (change_hazard, change_attention and
  // change_alternative and witness_prior also need change_detection = surprise,
  // volatile_after and volatile_hazard volatility = relearn); applyAssignments() refuses it
  // otherwise.
  Contradiction contradiction = Contradiction::OverwriteRepeated;
  Lapses lapses = Lapses::Doubt;
  WorldChange world_change = WorldChange::ForgetAll;
  /// theta_wc: with world_change = forget-all, a reward that contradicts the experience rule 2
  /// borrowed (Decision::analogy) from a category at a normalised similarity of at least this
  /// also marks a world change (that category's experience was as good as the object's own);
  /// 1 leaves only the contradiction on the object itself. In [0, 1].
  double theta_wc = 1.0;
  WorldChangeWeights world_change_weights = WorldChangeWeights::Equalize;
  ChangeDetection change_detection = ChangeDetection::Surprise;
  /// With change_detection = surprise: the probability, before any evidence, that the world
  /// changes at a given object. A change is believed once the evidence for it outweighs
  /// (1 - change_hazard) / change_hazard; in (0, 0.5].
  double change_hazard = 0.01;
  ChangeAttention change_attention = ChangeAttention::Hypotheses;
  ChangeAlternative change_alternative = ChangeAlternative::OneRightAction;
  WitnessPrior witness_prior = WitnessPrior::Alternative;
  WorldChangeCategories world_change_categories = WorldChangeCategories::Restart;
  IdenticalChange identical_change = IdenticalChange::Category;
  RepeatedSurprise repeated_surprise = RepeatedSurprise::Once;
  DoubtedSurprise doubted_surprise = DoubtedSurprise::Withheld;
  DoubtSettledBy doubt_settled_by = DoubtSettledBy::SameKind;
  FeatureMerge feature_merge = FeatureMerge::Nearest;
  FailedTies failed_ties = FailedTies::Hypotheses;
  FailedRetry failed_retry = FailedRetry::Record;
  UntriedMerge untried_merge = UntriedMerge::Wait;
  UntriedAnalogy untried_analogy = UntriedAnalogy::Object;
  ImpliedPositive implied_positive = ImpliedPositive::Conflicts;
  Volatility volatility = Volatility::Relearn;
  /// With volatility = relearn: how many noticed world changes make a world volatile. One
  /// change may be a single rearrangement; a second shows rules that keep changing. >= 1.
  double volatile_after = 2.0;
  /// With volatility = relearn: the probability of a change per object in a world whose rules
  /// keep changing. Each noticed change weighs log(volatile_hazard / change_hazard) for such a
  /// world, each object log((1 - volatile_hazard) / (1 - change_hazard)) against it, and once
  /// the sum exceeds 0 the world is volatile, as after volatile_after changes (D50). 0, or any
  /// value not above change_hazard, leaves volatile_after alone to decide. In [0, 0.5].
  double volatile_hazard = 0.05;

  // Forgetting (paper: Conclusion, "decay of erroneous single-occurrence categories").
  Decay decay = Decay::Unseen;
  /// With decay = unseen: the chance, for a category that recurs at the rate its objects so far
  /// show, of a silence as long as the one that removes it; in (0, 0.5].
  double decay_risk = 1e-5;

  // Graded rewards (paper: Conclusion, the "somatic markers" of its outlook).
  RewardValues reward_values = RewardValues::Estimate;
  /// With reward_values = estimate: a category whose best positive action so far is rewarded
  /// more than this below 1 (the best a reward says) tries, before settling for it, the
  /// actions it has not tried. Rewards of only +1 and -1 never make it try; 1 or more never
  /// does. In [0, 2].
  double better_margin = 0.1;

  /// The paper read as literally as its text allows: the configuration that reproduces it.
  static LearnerOptions reference();
  /// hybridcat's defaults (the field initialisers above).
  static LearnerOptions defaults();
  /// For a world whose rules change, such as the card-sorting test: every object keeps its
  /// own category (theta_mc = 1), every category that tried the rewarded action steers the
  /// weights (weight_evidence = every-witness, delta_aw = 0.3), a contradicted analogy from a
  /// category at least 0.3 similar marks a world change (theta_wc = 0.3), and rule 2, the
  /// similarity and the merges read the paper (docs/algorithm.md, D26-D29); a world change
  /// is noticed and acted on as the default does (D37, D38). In a world that does not change
  /// these cost accuracy. The default acts so once its world has changed twice (volatility =
  /// relearn); relearning itself ignores volatility, being as plastic from the start.
  static LearnerOptions relearning();
  /// "default", "reference" or "relearning"; an error lists the known names.
  static Result<LearnerOptions> preset(std::string_view name);
  static std::vector<std::string> presetNames();

  /// nullopt when every field is in range; otherwise an error naming the field and its value.
  std::optional<Error> validate() const;

  bool operator==(const LearnerOptions&) const = default;
};

/// A tunable option, described so that generic tools (the CLI's --set, the sweep) need no
/// per-option code.
struct ParameterInfo {
  std::string name;  ///< e.g. "theta_mc"
  std::string description;
  bool numeric = true;               ///< false for a choice between named readings
  double min = 0.0, max = 0.0;       ///< valid range of a numeric parameter
  std::vector<std::string> choices;  ///< names of a choice parameter
  /// What part of the learner it tunes: "merging", "world changes", ... Options of one group
  /// act together; `hybridcat params` lists them by group.
  std::string group;
  /// "world_change=forget-all" for an option that acts only under that reading (empty: always
  /// acts). Setting it where it does not act is refused (applyAssignments()).
  std::string acts_only_with;
};

/// All options of LearnerOptions, in a stable order.
const std::vector<ParameterInfo>& learnerParameters();

/// Sets the option `name` from text ("0.3", "refuse"); validates the value and leaves
/// `options` unchanged on error.
Status setParameter(LearnerOptions& options, std::string_view name, std::string_view value);

/// Applies "name=value" assignments (the CLI's --set) in order, then checks them as a whole:
/// each value must be valid, and each option assigned must act in the resulting options (an
/// option with acts_only_with needs that reading: theta_wc needs world_change=forget-all). On
/// an error `options` is unchanged.
Status applyAssignments(LearnerOptions& options, const std::vector<std::string>& assignments);

/// The option's current value as text.
Result<std::string> getParameter(const LearnerOptions& options, std::string_view name);

}  // namespace hybridcat::knowledge
