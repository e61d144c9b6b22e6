#include "hybridcat/knowledge/learner_options.h"

#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>

#include "hybridcat/core/enum_names.h"

namespace hybridcat::knowledge {
namespace {

constexpr EnumNames<FitTieRule, 3> kFitTieNames{"fit_tie",
                                                {{{FitTieRule::MostSpecific, "most-specific"},
                                                  {FitTieRule::MostObjects, "most-objects"},
                                                  {FitTieRule::Newest, "newest"}}}};
constexpr EnumNames<SharedNegative, 2> kSharedNegativeNames{
    "shared_negative",
    {{{SharedNegative::Agreement, "agreement"}, {SharedNegative::NoEvidence, "no-evidence"}}}};
constexpr EnumNames<DistinctPositives, 2> kDistinctPositivesNames{
    "distinct_positives",
    {{{DistinctPositives::Ignore, "ignore"}, {DistinctPositives::Disagreement, "disagreement"}}}};
constexpr EnumNames<UntriedChoice, 4> kUntriedChoiceNames{
    "untried_choice",
    {{{UntriedChoice::Uniform, "uniform"},
      {UntriedChoice::UnclaimedFirst, "unclaimed-first"},
      {UntriedChoice::LeastFailed, "least-failed"},
      {UntriedChoice::EvidenceFirst, "evidence-first"}}}};
constexpr EnumNames<UntriedTies, 2> kUntriedTiesNames{
    "untried_ties", {{{UntriedTies::Uniform, "uniform"}, {UntriedTies::Hypotheses, "hypotheses"}}}};
constexpr EnumNames<MergeAdaption, 2> kMergeAdaptionNames{
    "merge_adaption",
    {{{MergeAdaption::Always, "always"}, {MergeAdaption::Differing, "differing"}}}};
constexpr EnumNames<AnalogyFrom, 2> kAnalogyFromNames{
    "analogy_from",
    {{{AnalogyFrom::Positive, "positive"}, {AnalogyFrom::NonNegative, "non-negative"}}}};
constexpr EnumNames<Contradiction, 3> kContradictionNames{
    "contradiction",
    {{{Contradiction::Split, "split"},
      {Contradiction::OverwriteIdentical, "overwrite-identical"},
      {Contradiction::OverwriteRepeated, "overwrite-repeated"}}}};
constexpr EnumNames<Lapses, 2> kLapsesNames{
    "lapses", {{{Lapses::Believe, "believe"}, {Lapses::Doubt, "doubt"}}}};
constexpr EnumNames<WorldChange, 2> kWorldChangeNames{
    "world_change",
    {{{WorldChange::KeepOthers, "keep-others"}, {WorldChange::ForgetAll, "forget-all"}}}};
constexpr EnumNames<WorldChangeWeights, 2> kWorldChangeWeightsNames{
    "world_change_weights",
    {{{WorldChangeWeights::Keep, "keep"}, {WorldChangeWeights::Equalize, "equalize"}}}};
constexpr EnumNames<ChangeDetection, 2> kChangeDetectionNames{
    "change_detection",
    {{{ChangeDetection::Contradiction, "contradiction"}, {ChangeDetection::Surprise, "surprise"}}}};
constexpr EnumNames<ChangeAttention, 2> kChangeAttentionNames{
    "change_attention",
    {{{ChangeAttention::Weights, "weights"}, {ChangeAttention::Hypotheses, "hypotheses"}}}};
constexpr EnumNames<WitnessPrior, 2> kWitnessPriorNames{
    "witness_prior", {{{WitnessPrior::Even, "even"}, {WitnessPrior::Alternative, "alternative"}}}};
constexpr EnumNames<ChangeAlternative, 2> kChangeAlternativeNames{
    "change_alternative",
    {{{ChangeAlternative::EvenOdds, "even-odds"},
      {ChangeAlternative::OneRightAction, "one-right-action"}}}};
constexpr EnumNames<WorldChangeCategories, 2> kWorldChangeCategoriesNames{
    "world_change_categories",
    {{{WorldChangeCategories::Keep, "keep"}, {WorldChangeCategories::Restart, "restart"}}}};
constexpr EnumNames<UntriedMerge, 2> kUntriedMergeNames{
    "untried_merge", {{{UntriedMerge::Similarity, "similarity"}, {UntriedMerge::Wait, "wait"}}}};
constexpr EnumNames<UntriedAnalogy, 2> kUntriedAnalogyNames{
    "untried_analogy",
    {{{UntriedAnalogy::Category, "category"}, {UntriedAnalogy::Object, "object"}}}};
constexpr EnumNames<ImpliedPositive, 2> kImpliedPositiveNames{
    "implied_positive",
    {{{ImpliedPositive::Off, "off"}, {ImpliedPositive::Conflicts, "conflicts"}}}};
constexpr EnumNames<FailedTies, 2> kFailedTiesNames{
    "failed_ties", {{{FailedTies::Uniform, "uniform"}, {FailedTies::Hypotheses, "hypotheses"}}}};
constexpr EnumNames<FailedRetry, 3> kFailedRetryNames{"failed_retry",
                                                      {{{FailedRetry::Last, "last"},
                                                        {FailedRetry::Likelier, "likelier"},
                                                        {FailedRetry::Record, "record"}}}};
constexpr EnumNames<RepeatedSurprise, 2> kRepeatedSurpriseNames{
    "repeated_surprise",
    {{{RepeatedSurprise::Counts, "counts"}, {RepeatedSurprise::Once, "once"}}}};
constexpr EnumNames<DoubtedSurprise, 2> kDoubtedSurpriseNames{
    "doubted_surprise",
    {{{DoubtedSurprise::Counts, "counts"}, {DoubtedSurprise::Withheld, "withheld"}}}};
constexpr EnumNames<DoubtSettledBy, 2> kDoubtSettledByNames{
    "doubt_settled_by",
    {{{DoubtSettledBy::NextReward, "next-reward"}, {DoubtSettledBy::SameKind, "same-kind"}}}};
constexpr EnumNames<IdenticalChange, 2> kIdenticalChangeNames{
    "identical_change",
    {{{IdenticalChange::World, "world"}, {IdenticalChange::Category, "category"}}}};
constexpr EnumNames<FeatureMerge, 2> kFeatureMergeNames{
    "feature_merge", {{{FeatureMerge::Alike, "alike"}, {FeatureMerge::Nearest, "nearest"}}}};
constexpr EnumNames<MergeCheck, 3> kMergeCheckNames{"merge_check",
                                                    {{{MergeCheck::AllPairs, "all-pairs"},
                                                      {MergeCheck::Touched, "touched"},
                                                      {MergeCheck::Bounded, "bounded"}}}};
constexpr EnumNames<FitTest, 3> kFitTestNames{"fit_test",
                                              {{{FitTest::PerFeature, "per-feature"},
                                                {FitTest::Joint, "joint"},
                                                {FitTest::JointFirst, "joint-first"}}}};
constexpr EnumNames<MergeSpan, 2> kMergeSpanNames{
    "merge_span",
    {{{MergeSpan::AnyFeatures, "any-features"}, {MergeSpan::OneFeature, "one-feature"}}}};
constexpr EnumNames<WeightEvidence, 3> kWeightEvidenceNames{
    "weight_evidence",
    {{{WeightEvidence::PaperCases, "paper-cases"},
      {WeightEvidence::EveryWitness, "every-witness"},
      {WeightEvidence::Hypotheses, "hypotheses"}}}};
constexpr EnumNames<FeatureSimilarity, 4> kFeatureSimilarityNames{
    "feature_similarity",
    {{{FeatureSimilarity::Paper, "paper"},
      {FeatureSimilarity::ExpectedNearest, "expected-nearest"},
      {FeatureSimilarity::Expected, "expected"},
      {FeatureSimilarity::NearestSpread, "nearest-spread"}}}};
constexpr EnumNames<AnalogyRule, 2> kAnalogyRuleNames{
    "analogy_rule",
    {{{AnalogyRule::MostSimilarLender, "most-similar-lender"},
      {AnalogyRule::EvidenceVote, "evidence-vote"}}}};
constexpr EnumNames<MergeEvidence, 4> kMergeEvidenceNames{
    "merge_evidence",
    {{{MergeEvidence::Similarity, "similarity"},
      {MergeEvidence::SharedPositive, "shared-positive"},
      {MergeEvidence::SamePositives, "same-positives"},
      {MergeEvidence::OnePositive, "one-positive"}}}};
constexpr EnumNames<MergeConflict, 3> kMergeConflictNames{
    "merge_conflict",
    {{{MergeConflict::KeepLarger, "keep-larger"},
      {MergeConflict::Refuse, "refuse"},
      {MergeConflict::RefuseDistinct, "refuse-distinct"}}}};
constexpr EnumNames<Decay, 2> kDecayNames{"decay",
                                          {{{Decay::Off, "off"}, {Decay::Unseen, "unseen"}}}};
constexpr EnumNames<RewardValues, 2> kRewardValuesNames{
    "reward_values", {{{RewardValues::Sign, "sign"}, {RewardValues::Estimate, "estimate"}}}};
constexpr EnumNames<Volatility, 2> kVolatilityNames{
    "volatility", {{{Volatility::Ignore, "ignore"}, {Volatility::Relearn, "relearn"}}}};

// Shortest text that reads back as the same double.
std::string formatNumber(double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::optional<double> parseNumber(std::string_view text) {
  double value = 0.0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

// One entry per option: how to describe, read and write it.
struct Accessor {
  ParameterInfo info;
  std::function<std::string(const LearnerOptions&)> get;
  std::function<double(const LearnerOptions&)> number;         // numeric options only
  std::function<bool(LearnerOptions&, std::string_view)> set;  // false: not a valid value
};

// What each option tunes, and the reading an option needs to act at all.
std::string groupOf(std::string_view name) {
  static const std::map<std::string_view, std::string_view> kGroups{
      {"rho_ra", "exploration"},
      {"delta_aw", "weights"},
      {"theta_mc", "merging"},
      {"theta_mf", "categories"},
      {"theta_wc", "world changes"},
      {"fit_tie", "categories"},
      {"fit_test", "categories"},
      {"shared_negative", "merging"},
      {"distinct_positives", "merging"},
      {"merge_conflict", "merging"},
      {"untried_choice", "action selection"},
      {"merge_adaption", "weights"},
      {"contradiction", "world changes"},
      {"lapses", "world changes"},
      {"world_change", "world changes"},
      {"world_change_weights", "world changes"},
      {"weight_evidence", "weights"},
      {"analogy_from", "action selection"},
      {"feature_similarity", "similarity"},
      {"analogy_rule", "action selection"},
      {"analogy_tau", "action selection"},
      {"theta_mn", "merging"},
      {"merge_evidence", "merging"},
      {"change_detection", "world changes"},
      {"change_hazard", "world changes"},
      {"change_attention", "world changes"},
      {"world_change_categories", "world changes"},
      {"merge_check", "merging"},
      {"merge_span", "merging"},
      {"volatility", "world changes"},
      {"volatile_after", "world changes"},
      {"untried_ties", "action selection"},
      {"change_alternative", "world changes"},
      {"witness_prior", "world changes"},
      {"volatile_hazard", "world changes"},
      {"decay", "forgetting"},
      {"decay_risk", "forgetting"},
      {"reward_values", "rewards"},
      {"better_margin", "rewards"},
      {"merge_confirmations", "merging"},
      {"identical_change", "world changes"},
      {"feature_merge", "merging"},
      {"repeated_surprise", "world changes"},
      {"doubted_surprise", "world changes"},
      {"doubt_settled_by", "world changes"},
      {"failed_ties", "action selection"},
      {"failed_retry", "action selection"},
      {"untried_merge", "merging"},
      {"untried_analogy", "action selection"},
      {"implied_positive", "merging"},
  };
  const auto found = kGroups.find(name);
  return found == kGroups.end() ? std::string() : std::string(found->second);
}

std::string actsOnlyWith(std::string_view name) {
  static const std::map<std::string_view, std::string_view> kNeeds{
      {"theta_wc", "world_change=forget-all"},
      {"world_change_weights", "world_change=forget-all"},
      {"analogy_tau", "analogy_rule=evidence-vote"},
      {"theta_mn", "merge_evidence=shared-positive"},
      {"change_detection", "world_change=forget-all"},
      {"change_hazard", "change_detection=surprise"},
      {"change_attention", "change_detection=surprise"},
      {"world_change_categories", "world_change=forget-all"},
      {"volatility", "world_change=forget-all"},
      {"volatile_after", "volatility=relearn"},
      {"untried_ties", "untried_choice=least-failed"},
      {"change_alternative", "change_detection=surprise"},
      {"witness_prior", "change_detection=surprise"},
      {"volatile_hazard", "volatility=relearn"},
      {"decay_risk", "decay=unseen"},
      {"better_margin", "reward_values=estimate"},
      {"merge_confirmations", "lapses=doubt"},
      {"identical_change", "change_detection=surprise"},
      {"repeated_surprise", "change_detection=surprise"},
      {"doubted_surprise", "lapses=doubt"},
      {"doubt_settled_by", "lapses=doubt"},
      {"feature_merge", "merge_evidence=shared-positive"},
      {"failed_ties", "lapses=doubt"},
      {"failed_retry", "lapses=doubt"},
  };
  const auto found = kNeeds.find(name);
  return found == kNeeds.end() ? std::string() : std::string(found->second);
}

Accessor numeric(const std::string& name,
                 std::string description,
                 double min,
                 double max,
                 double LearnerOptions::*field) {
  Accessor accessor;
  accessor.info = {name,          std::move(description), true, min, max, {},
                   groupOf(name), actsOnlyWith(name)};
  accessor.get = [field](const LearnerOptions& o) { return formatNumber(o.*field); };
  accessor.number = [field](const LearnerOptions& o) { return o.*field; };
  accessor.set = [field](LearnerOptions& o, std::string_view text) {
    auto value = parseNumber(text);
    if (!value) return false;
    o.*field = *value;
    return true;
  };
  return accessor;
}

template <typename Enum, std::size_t N>
Accessor choice(const std::string& name,
                std::string description,
                const EnumNames<Enum, N>& names,
                Enum LearnerOptions::*field) {
  Accessor accessor;
  accessor.info = {name, std::move(description), false,         0.0,
                   0.0,  names.names(),          groupOf(name), actsOnlyWith(name)};
  accessor.get = [field, &names](const LearnerOptions& o) {
    return std::string(names.name(o.*field));
  };
  accessor.set = [field, &names](LearnerOptions& o, std::string_view text) {
    auto value = names.find(text);
    if (!value) return false;
    o.*field = *value;
    return true;
  };
  return accessor;
}

const std::vector<Accessor>& accessors() {
  static const std::vector<Accessor> table = {
      numeric("rho_ra", "probability of a random action instead of the selection rules", 0.0, 1.0,
              &LearnerOptions::rho_ra),
      numeric("delta_aw", "amount one weight adaption moves between attributes", 0.0, 3.0,
              &LearnerOptions::delta_aw),
      numeric("theta_mc", "normalised similarity at which two categories merge", -1.0, 1.0,
              &LearnerOptions::theta_mc),
      numeric("theta_mf", "interval distance at or below which feature vectors merge", 0.0, 2.0,
              &LearnerOptions::theta_mf),
      numeric("theta_wc",
              "similarity of the category an analogy borrowed from at which its failure is a "
              "world change (1: only a contradiction on the object itself)",
              0.0, 1.0, &LearnerOptions::theta_wc),
      choice("fit_tie", "which category gets an object that fits several", kFitTieNames,
             &LearnerOptions::fit_tie),
      choice("fit_test",
             "which objects a category admits: any combination of its vectors per feature, or "
             "only the combinations its objects showed together",
             kFitTestNames, &LearnerOptions::fit_test),
      choice("shared_negative", "how a failure both categories share counts in sigma_e",
             kSharedNegativeNames, &LearnerOptions::shared_negative),
      choice("distinct_positives", "whether positives on different actions count as -1",
             kDistinctPositivesNames, &LearnerOptions::distinct_positives),
      choice("merge_conflict", "merging categories with a positive/negative conflict",
             kMergeConflictNames, &LearnerOptions::merge_conflict),
      choice("untried_choice", "how rule 3 picks among actions that have not failed",
             kUntriedChoiceNames, &LearnerOptions::untried_choice),
      choice("merge_adaption", "which merges adapt the weights", kMergeAdaptionNames,
             &LearnerOptions::merge_adaption),
      choice("contradiction", "what a reward contradicting the kept one does", kContradictionNames,
             &LearnerOptions::contradiction),
      choice("lapses", "whether a reward against a confirmed experience may be a lapse",
             kLapsesNames, &LearnerOptions::lapses),
      choice("world_change", "what the other categories do when the world changed",
             kWorldChangeNames, &LearnerOptions::world_change),
      choice("world_change_weights", "what a world change does to the feature weights",
             kWorldChangeWeightsNames, &LearnerOptions::world_change_weights),
      choice("weight_evidence", "which categories a reward lets adapt the weights",
             kWeightEvidenceNames, &LearnerOptions::weight_evidence),
      choice("analogy_from", "which similarity lets a category lend its action (rule 2)",
             kAnalogyFromNames, &LearnerOptions::analogy_from),
      choice("feature_similarity",
             "how equation 2 weighs a vector's best partner among another category's vectors",
             kFeatureSimilarityNames, &LearnerOptions::feature_similarity),
      choice("analogy_rule", "how rule 2 borrows from similar categories", kAnalogyRuleNames,
             &LearnerOptions::analogy_rule),
      numeric("analogy_tau", "evidence-vote: a vote weighs exp(similarity / analogy_tau)", 1e-3,
              10.0, &LearnerOptions::analogy_tau),
      numeric("theta_mn",
              "shared-positive merges: similarity of the features alone at which a category "
              "that only failed joins another (1: only when they look the same)",
              -1.0, 1.0, &LearnerOptions::theta_mn),
      choice("merge_evidence", "what a merge needs besides theta_mc", kMergeEvidenceNames,
             &LearnerOptions::merge_evidence),
      choice("change_detection",
             "what marks a world change besides a contradiction on the object itself",
             kChangeDetectionNames, &LearnerOptions::change_detection),
      numeric("change_hazard",
              "surprise: the prior probability of a world change at any one object, which sets "
              "the odds its evidence must reach",
              1e-6, 0.5, &LearnerOptions::change_hazard),
      choice("change_attention",
             "surprise: in which features a category must be alike to an object to predict its "
             "reward: the weighted ones, or each set of features by how well it predicted so far",
             kChangeAttentionNames, &LearnerOptions::change_attention),
      choice("world_change_categories", "what a world change does to the categories themselves",
             kWorldChangeCategoriesNames, &LearnerOptions::world_change_categories),
      choice("merge_check",
             "which pairs the merge check looks at after the weights moved: every pair, those "
             "with a category the step touched, or every pair up to 129 categories and the "
             "touched ones beyond",
             kMergeCheckNames, &LearnerOptions::merge_check),
      choice("merge_span",
             "whether a pair that differs in two features or more may merge (merged, it would "
             "admit every combination of their features)",
             kMergeSpanNames, &LearnerOptions::merge_span),
      choice("volatility",
             "whether a world that changed volatile_after times makes the learner act as "
             "`relearning` (no merges, every witness steers the weights, failed analogies alarm)",
             kVolatilityNames, &LearnerOptions::volatility),
      numeric("volatile_after", "relearn: the noticed world changes that make a world volatile",
              1.0, 1e9, &LearnerOptions::volatile_after),
      choice("untried_ties",
             "least-failed: how rule 3 chooses among equally failed actions once every action "
             "is claimed: uniformly, or by the hypotheses' probability of a positive reward",
             kUntriedTiesNames, &LearnerOptions::untried_ties),
      choice("change_alternative",
             "surprise: what a reward would be had the world changed: either as likely, or "
             "positive for one action in all",
             kChangeAlternativeNames, &LearnerOptions::change_alternative),
      choice("witness_prior",
             "surprise: what the witnesses predict before any has a say: either reward as "
             "likely, or as a changed world would make it (so that no witness, no evidence)",
             kWitnessPriorNames, &LearnerOptions::witness_prior),
      numeric("volatile_hazard",
              "relearn: the chance of a change per object in a world whose rules keep "
              "changing, weighed against change_hazard by the changes noticed (0: off)",
              0.0, 0.5, &LearnerOptions::volatile_hazard),
      choice("decay",
             "whether a category unseen for longer than its own rate of objects makes likely "
             "is removed",
             kDecayNames, &LearnerOptions::decay),
      numeric("decay_risk",
              "unseen: the chance, for a category recurring at its own rate, of a silence as "
              "long as the one that removes it",
              1e-12, 0.5, &LearnerOptions::decay_risk),
      choice("reward_values",
             "what a graded reward in [-1, 1] leaves in an experience: its sign, or also the "
             "mean of the rewards with their count, by which the best action is chosen",
             kRewardValuesNames, &LearnerOptions::reward_values),
      numeric("better_margin",
              "estimate: how far below 1 a category's best action may be rewarded before it "
              "tries the actions it has not tried (1 or more: never)",
              0.0, 2.0, &LearnerOptions::better_margin),
      numeric("merge_confirmations",
              "two categories whose shared positive action was confirmed this many times in "
              "each merge at any non-negative similarity, whatever theta_mc below 1 (0: off)",
              0.0, 1000.0, &LearnerOptions::merge_confirmations),
      choice("identical_change",
             "what a contradicted category of one repeated object says: the world changed, or "
             "only its own rule (the change detector judges the world)",
             kIdenticalChangeNames, &LearnerOptions::identical_change),
      choice("repeated_surprise",
             "how often the change detector hears one category's surprise: every time, or, "
             "once a lapse was seen, once until another category is surprised",
             kRepeatedSurpriseNames, &LearnerOptions::repeated_surprise),
      choice("doubted_surprise",
             "what the change detector hears of a reward doubted as a lapse: its surprise at "
             "once, or, once a lapse was seen, nothing until the next reward upholds it",
             kDoubtedSurpriseNames, &LearnerOptions::doubted_surprise),
      choice("doubt_settled_by",
             "which reward settles one doubted as a lapse: the next of its category and action, "
             "or, once a lapse was seen, the next of an object of the same kind",
             kDoubtSettledByNames, &LearnerOptions::doubt_settled_by),
      choice("feature_merge",
             "which category a category may join by its features alone (no positive action "
             "shared): any alike by theta_mn, or only the one most alike to it of all",
             kFeatureMergeNames, &LearnerOptions::feature_merge),
      choice("failed_ties",
             "how rule 3 chooses among the least confirmed failures once every action failed",
             kFailedTiesNames, &LearnerOptions::failed_ties),
      choice("failed_retry",
             "whether rule 3 may retry a failed action before the untried ones: never, or, once "
             "a lapse was seen, where the alike categories make a lapse the likelier story "
             "(record: its failures weighed against the rewards that confirmed it before)",
             kFailedRetryNames, &LearnerOptions::failed_retry),
      choice("untried_merge",
             "whether a category with no experience yet (one a new task took over from another) "
             "merges by similarity, or waits for its first reward",
             kUntriedMergeNames, &LearnerOptions::untried_merge),
      choice("untried_analogy",
             "what a category with no experience yet (one a new task took over from another) "
             "is compared by when alike categories vote for its action: its intervals, or the "
             "object it was just given",
             kUntriedAnalogyNames, &LearnerOptions::untried_analogy),
      choice("implied_positive",
             "whether the merge check takes the one action a category has not tried, every "
             "other having failed, as its good one, so that categories whose failures point to "
             "different actions do not merge",
             kImpliedPositiveNames, &LearnerOptions::implied_positive),
  };
  return table;
}

const Accessor* findAccessor(std::string_view name) {
  for (const Accessor& accessor : accessors()) {
    if (accessor.info.name == name) return &accessor;
  }
  return nullptr;
}

Error unknownParameter(std::string_view name) {
  std::string known;
  for (const Accessor& accessor : accessors()) {
    known += (known.empty() ? "" : ", ") + accessor.info.name;
  }
  return Error{ErrorCode::InvalidArgument,
               "unknown parameter '" + std::string(name) + "' (known: " + known + ")"};
}

}  // namespace

const EnumNames<FitTieRule, 3>& enumNames(FitTieRule) { return kFitTieNames; }
const EnumNames<SharedNegative, 2>& enumNames(SharedNegative) { return kSharedNegativeNames; }
const EnumNames<DistinctPositives, 2>& enumNames(DistinctPositives) {
  return kDistinctPositivesNames;
}
const EnumNames<UntriedChoice, 4>& enumNames(UntriedChoice) { return kUntriedChoiceNames; }
const EnumNames<UntriedTies, 2>& enumNames(UntriedTies) { return kUntriedTiesNames; }
const EnumNames<MergeAdaption, 2>& enumNames(MergeAdaption) { return kMergeAdaptionNames; }
const EnumNames<AnalogyFrom, 2>& enumNames(AnalogyFrom) { return kAnalogyFromNames; }
const EnumNames<Contradiction, 3>& enumNames(Contradiction) { return kContradictionNames; }
const EnumNames<WorldChange, 2>& enumNames(WorldChange) { return kWorldChangeNames; }
const EnumNames<WorldChangeWeights, 2>& enumNames(WorldChangeWeights) {
  return kWorldChangeWeightsNames;
}
const EnumNames<WeightEvidence, 3>& enumNames(WeightEvidence) { return kWeightEvidenceNames; }
const EnumNames<ChangeDetection, 2>& enumNames(ChangeDetection) { return kChangeDetectionNames; }
const EnumNames<ChangeAttention, 2>& enumNames(ChangeAttention) { return kChangeAttentionNames; }
const EnumNames<ChangeAlternative, 2>& enumNames(ChangeAlternative) {
  return kChangeAlternativeNames;
}
const EnumNames<WitnessPrior, 2>& enumNames(WitnessPrior) { return kWitnessPriorNames; }
const EnumNames<WorldChangeCategories, 2>& enumNames(WorldChangeCategories) {
  return kWorldChangeCategoriesNames;
}
const EnumNames<IdenticalChange, 2>& enumNames(IdenticalChange) { return kIdenticalChangeNames; }
const EnumNames<RepeatedSurprise, 2>& enumNames(RepeatedSurprise) { return kRepeatedSurpriseNames; }
const EnumNames<DoubtedSurprise, 2>& enumNames(DoubtedSurprise) { return kDoubtedSurpriseNames; }
const EnumNames<DoubtSettledBy, 2>& enumNames(DoubtSettledBy) { return kDoubtSettledByNames; }
const EnumNames<FeatureMerge, 2>& enumNames(FeatureMerge) { return kFeatureMergeNames; }
const EnumNames<FailedTies, 2>& enumNames(FailedTies) { return kFailedTiesNames; }
const EnumNames<FailedRetry, 3>& enumNames(FailedRetry) { return kFailedRetryNames; }
const EnumNames<UntriedMerge, 2>& enumNames(UntriedMerge) { return kUntriedMergeNames; }
const EnumNames<UntriedAnalogy, 2>& enumNames(UntriedAnalogy) { return kUntriedAnalogyNames; }
const EnumNames<ImpliedPositive, 2>& enumNames(ImpliedPositive) { return kImpliedPositiveNames; }
const EnumNames<MergeCheck, 3>& enumNames(MergeCheck) { return kMergeCheckNames; }
const EnumNames<MergeSpan, 2>& enumNames(MergeSpan) { return kMergeSpanNames; }
const EnumNames<FitTest, 3>& enumNames(FitTest) { return kFitTestNames; }
const EnumNames<FeatureSimilarity, 4>& enumNames(FeatureSimilarity) {
  return kFeatureSimilarityNames;
}
const EnumNames<AnalogyRule, 2>& enumNames(AnalogyRule) { return kAnalogyRuleNames; }
const EnumNames<MergeEvidence, 4>& enumNames(MergeEvidence) { return kMergeEvidenceNames; }
const EnumNames<MergeConflict, 3>& enumNames(MergeConflict) { return kMergeConflictNames; }
const EnumNames<Volatility, 2>& enumNames(Volatility) { return kVolatilityNames; }
const EnumNames<Decay, 2>& enumNames(Decay) { return kDecayNames; }
const EnumNames<RewardValues, 2>& enumNames(RewardValues) { return kRewardValuesNames; }

std::string_view toString(FitTieRule value) { return kFitTieNames.name(value); }
std::string_view toString(FeatureSimilarity value) { return kFeatureSimilarityNames.name(value); }
std::string_view toString(AnalogyRule value) { return kAnalogyRuleNames.name(value); }
std::string_view toString(MergeEvidence value) { return kMergeEvidenceNames.name(value); }
std::string_view toString(SharedNegative value) { return kSharedNegativeNames.name(value); }
std::string_view toString(DistinctPositives value) { return kDistinctPositivesNames.name(value); }
std::string_view toString(MergeConflict value) { return kMergeConflictNames.name(value); }
std::string_view toString(UntriedChoice value) { return kUntriedChoiceNames.name(value); }
std::string_view toString(UntriedTies value) { return kUntriedTiesNames.name(value); }
std::string_view toString(MergeAdaption value) { return kMergeAdaptionNames.name(value); }
std::string_view toString(AnalogyFrom value) { return kAnalogyFromNames.name(value); }
std::string_view toString(Contradiction value) { return kContradictionNames.name(value); }
std::string_view toString(WorldChange value) { return kWorldChangeNames.name(value); }
std::string_view toString(WeightEvidence value) { return kWeightEvidenceNames.name(value); }
std::string_view toString(ChangeDetection value) { return kChangeDetectionNames.name(value); }
std::string_view toString(ChangeAttention value) { return kChangeAttentionNames.name(value); }
std::string_view toString(ChangeAlternative value) { return kChangeAlternativeNames.name(value); }
std::string_view toString(WitnessPrior value) { return kWitnessPriorNames.name(value); }
std::string_view toString(WorldChangeCategories value) {
  return kWorldChangeCategoriesNames.name(value);
}
std::string_view toString(MergeCheck value) { return kMergeCheckNames.name(value); }
std::string_view toString(IdenticalChange value) { return kIdenticalChangeNames.name(value); }
std::string_view toString(RepeatedSurprise value) { return kRepeatedSurpriseNames.name(value); }
std::string_view toString(DoubtedSurprise value) { return kDoubtedSurpriseNames.name(value); }
std::string_view toString(DoubtSettledBy value) { return kDoubtSettledByNames.name(value); }
std::string_view toString(FeatureMerge value) { return kFeatureMergeNames.name(value); }
std::string_view toString(FailedTies value) { return kFailedTiesNames.name(value); }
std::string_view toString(FailedRetry value) { return kFailedRetryNames.name(value); }
std::string_view toString(UntriedMerge value) { return kUntriedMergeNames.name(value); }
std::string_view toString(UntriedAnalogy value) { return kUntriedAnalogyNames.name(value); }
std::string_view toString(ImpliedPositive value) { return kImpliedPositiveNames.name(value); }
std::string_view toString(MergeSpan value) { return kMergeSpanNames.name(value); }
std::string_view toString(FitTest value) { return kFitTestNames.name(value); }
std::string_view toString(Volatility value) { return kVolatilityNames.name(value); }
std::string_view toString(Lapses value) { return kLapsesNames.name(value); }
std::string_view toString(Decay value) { return kDecayNames.name(value); }
std::string_view toString(RewardValues value) { return kRewardValuesNames.name(value); }
std::string_view toString(WorldChangeWeights value) { return kWorldChangeWeightsNames.name(value); }

LearnerOptions LearnerOptions::reference() {
  LearnerOptions options;
  options.fit_tie = FitTieRule::MostSpecific;
  options.shared_negative = SharedNegative::Agreement;
  options.distinct_positives = DistinctPositives::Ignore;
  options.merge_conflict = MergeConflict::KeepLarger;
  options.untried_choice = UntriedChoice::Uniform;
  options.merge_adaption = MergeAdaption::Always;
  options.analogy_from = AnalogyFrom::Positive;
  options.contradiction = Contradiction::Split;
  options.lapses = Lapses::Believe;
  options.decay = Decay::Off;
  options.reward_values = RewardValues::Sign;
  options.world_change = WorldChange::KeepOthers;
  options.weight_evidence = WeightEvidence::PaperCases;
  options.world_change_weights = WorldChangeWeights::Keep;
  options.feature_similarity = FeatureSimilarity::Paper;
  options.analogy_rule = AnalogyRule::MostSimilarLender;
  options.merge_evidence = MergeEvidence::Similarity;
  options.theta_mn = 1.0;
  options.change_detection = ChangeDetection::Contradiction;
  options.change_attention = ChangeAttention::Weights;
  options.change_alternative = ChangeAlternative::EvenOdds;
  options.witness_prior = WitnessPrior::Even;
  options.volatile_hazard = 0.0;
  options.untried_ties = UntriedTies::Uniform;
  options.world_change_categories = WorldChangeCategories::Keep;
  options.merge_check = MergeCheck::AllPairs;
  options.merge_span = MergeSpan::AnyFeatures;
  options.fit_test = FitTest::PerFeature;
  options.volatility = Volatility::Ignore;
  options.merge_confirmations = 0.0;
  options.identical_change = IdenticalChange::World;
  options.repeated_surprise = RepeatedSurprise::Counts;
  options.doubted_surprise = DoubtedSurprise::Counts;
  options.doubt_settled_by = DoubtSettledBy::NextReward;
  options.feature_merge = FeatureMerge::Alike;
  options.failed_ties = FailedTies::Uniform;
  options.failed_retry = FailedRetry::Last;
  options.untried_merge = UntriedMerge::Similarity;
  options.untried_analogy = UntriedAnalogy::Category;
  options.implied_positive = ImpliedPositive::Off;
  return options;
}

LearnerOptions LearnerOptions::defaults() { return LearnerOptions{}; }

LearnerOptions LearnerOptions::relearning() {
  LearnerOptions options;
  // The default's readings up to D29 and from D37 on; D30-D34 do not help a world of one card
  // per category (docs/algorithm.md).
  options.merge_conflict = MergeConflict::Refuse;
  options.contradiction = Contradiction::OverwriteIdentical;
  // A world of changing rules: every contradiction is news.
  options.lapses = Lapses::Believe;
  options.feature_similarity = FeatureSimilarity::Paper;
  options.analogy_rule = AnalogyRule::MostSimilarLender;
  options.merge_evidence = MergeEvidence::Similarity;
  options.theta_mn = 1.0;
  options.theta_mc = 1.0;
  options.merge_confirmations = 0.0;  // never merges
  options.delta_aw = 0.3;
  options.theta_wc = 0.3;
  options.weight_evidence = WeightEvidence::EveryWitness;
  // Already as plastic as a volatile world makes the default; without it, `--set delta_aw=0.05`
  // and the like would take effect only until the second world change.
  options.volatility = Volatility::Ignore;
  // Its card test measures the same either way but with the key cards hidden, where `category`
  // completes fewer standard tests (docs/algorithm.md, D55).
  options.identical_change = IdenticalChange::World;
  options.repeated_surprise = RepeatedSurprise::Counts;
  options.doubted_surprise = DoubtedSurprise::Counts;
  options.doubt_settled_by = DoubtSettledBy::NextReward;
  return options;
}

std::vector<std::string> LearnerOptions::presetNames() {
  return {"default", "reference", "relearning"};
}

Result<LearnerOptions> LearnerOptions::preset(std::string_view name) {
  if (name == "default") return defaults();
  if (name == "reference") return reference();
  if (name == "relearning") return relearning();
  return Error{ErrorCode::InvalidArgument, "unknown configuration '" + std::string(name) +
                                               "' (known: default, reference, relearning)"};
}

std::optional<Error> LearnerOptions::validate() const {
  for (const Accessor& accessor : accessors()) {
    if (!accessor.info.numeric) continue;
    const double value = accessor.number(*this);
    if (!(value >= accessor.info.min && value <= accessor.info.max)) {
      return Error{ErrorCode::InvalidArgument, accessor.info.name + " = " + accessor.get(*this) +
                                                   " is outside [" +
                                                   formatNumber(accessor.info.min) + ", " +
                                                   formatNumber(accessor.info.max) + "]"};
    }
  }
  return std::nullopt;
}

const std::vector<ParameterInfo>& learnerParameters() {
  static const std::vector<ParameterInfo> infos = [] {
    std::vector<ParameterInfo> out;
    for (const Accessor& accessor : accessors()) out.push_back(accessor.info);
    return out;
  }();
  return infos;
}

Status setParameter(LearnerOptions& options, std::string_view name, std::string_view value) {
  const Accessor* accessor = findAccessor(name);
  if (!accessor) return unknownParameter(name);
  LearnerOptions candidate = options;
  if (!accessor->set(candidate, value)) {
    std::string expected = "a number";
    if (!accessor->info.numeric) {
      expected.clear();
      for (const auto& c : accessor->info.choices) expected += (expected.empty() ? "" : ", ") + c;
      expected = "one of " + expected;
    }
    return Error{ErrorCode::InvalidArgument,
                 std::string(name) + ": '" + std::string(value) + "' is not " + expected};
  }
  if (auto error = candidate.validate()) return *error;
  options = candidate;
  return Ok{};
}

Status applyAssignments(LearnerOptions& options, const std::vector<std::string>& assignments) {
  LearnerOptions changed = options;
  std::vector<std::string> assigned;
  for (const std::string& assignment : assignments) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) {
      return Error{ErrorCode::InvalidArgument,
                   "'" + assignment + "': expected name=value (see hybridcat params)"};
    }
    const std::string name = assignment.substr(0, equals);
    if (auto status = setParameter(changed, name, assignment.substr(equals + 1)); !status) {
      return status.error();
    }
    assigned.push_back(name);
  }
  // As a whole: an option set where it cannot act is a mistake, not a no-op to keep quiet.
  for (const std::string& name : assigned) {
    const std::string needs = findAccessor(name)->info.acts_only_with;
    if (needs.empty()) continue;
    const auto equals = needs.find('=');
    const std::string reading = needs.substr(0, equals);
    const std::string current = getParameter(changed, reading).value();
    if (current != needs.substr(equals + 1)) {
      return Error{ErrorCode::InvalidArgument, name + " acts only with " + needs + ", and " +
                                                   reading + " is " + current +
                                                   " here: set both, or neither"};
    }
  }
  options = changed;
  return Ok{};
}

Result<std::string> getParameter(const LearnerOptions& options, std::string_view name) {
  const Accessor* accessor = findAccessor(name);
  if (!accessor) return unknownParameter(name);
  return accessor->get(options);
}

}  // namespace hybridcat::knowledge
