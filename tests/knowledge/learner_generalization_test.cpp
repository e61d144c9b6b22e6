// The options by which hybridcat's default generalizes across noise, task families and rule
// changes (docs/algorithm.md, D30-D35), each against the reading it replaces.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/similarity.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner make(LearnerOptions options, std::uint64_t seed = 3) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, seed)
      .value();
}

void reward(Learner& learner, const std::vector<double>& object, ActionId action, Reward r) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  ASSERT_TRUE(learner.reward(d, r).ok());
}

std::vector<double> values(const SortingObject& object) { return {object.begin(), object.end()}; }

std::size_t countEvents(const Learner& learner, Event::Kind kind) {
  std::size_t n = 0;
  for (const Event& e : learner.lastEvents()) n += e.kind == kind;
  return n;
}

// A color feature with one red and one green vector, two objects each.
std::vector<IntervalVector> redAndGreen() {
  auto red = IntervalVector::point(std::vector<double>{1, 0, 0, 0});
  auto green = IntervalVector::point(std::vector<double>{0, 1, 0, 0});
  red.count = 2;
  green.count = 2;
  return {red, green};
}

TEST(FeatureSimilarityReadings, PaperDiscountsEveryVectorByBothProbabilities) {
  const std::vector<IntervalVector> red{IntervalVector::point(std::vector<double>{1, 0, 0, 0})};
  // The red object matches the red vector exactly, but P = 1/2 halves it.
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, redAndGreen(), 4, FeatureSimilarity::Paper), 0.5);
  // Its nearest partner counts in full.
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, redAndGreen(), 4, FeatureSimilarity::ExpectedNearest),
                   1.0);
  // The mean over members: half red (1), half green (1 - 2 = -1).
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, redAndGreen(), 4, FeatureSimilarity::Expected), 0.0);
}

// A category of red and green members says less about color than one of red members alone:
// its spread (the mean distance between two members over 2) is 1/2, and a red object's nearest
// partner counts sqrt(1 - 1/2). Two vectors that noise split apart keep nearly their full say.
TEST(FeatureSimilarityReadings, NearestSpreadDiscountsWhatACategoryVariesIn) {
  const std::vector<IntervalVector> red{IntervalVector::point(std::vector<double>{1, 0, 0, 0})};
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, redAndGreen(), 4, FeatureSimilarity::NearestSpread),
                   std::sqrt(0.5));
  auto reddish = IntervalVector::point(std::vector<double>{0.9, 0.1, 0, 0});
  auto redder = IntervalVector::point(std::vector<double>{1, 0, 0, 0});
  const std::vector<IntervalVector> noisy_red{reddish, redder};
  // Members 0.2 apart: spread 0.05.
  EXPECT_DOUBLE_EQ(featureSimilarity(red, 1, noisy_red, 2, FeatureSimilarity::NearestSpread),
                   std::sqrt(0.95) *
                       featureSimilarity(red, 1, noisy_red, 2, FeatureSimilarity::ExpectedNearest));
  EXPECT_EQ(featureSimilarity(noisy_red, 2, redAndGreen(), 4, FeatureSimilarity::NearestSpread),
            featureSimilarity(redAndGreen(), 4, noisy_red, 2, FeatureSimilarity::NearestSpread));
}

TEST(FeatureSimilarityReadings, AllReadingsAgreeOnSingleVectors) {
  const std::vector<IntervalVector> a{IntervalVector::point(std::vector<double>{0.7, 0.1, 0.2})};
  const std::vector<IntervalVector> b{IntervalVector::point(std::vector<double>{0.5, 0.3, 0.2})};
  const double paper = featureSimilarity(a, 1, b, 1, FeatureSimilarity::Paper);
  EXPECT_DOUBLE_EQ(featureSimilarity(a, 1, b, 1, FeatureSimilarity::ExpectedNearest), paper);
  EXPECT_DOUBLE_EQ(featureSimilarity(a, 1, b, 1, FeatureSimilarity::Expected), paper);
  EXPECT_DOUBLE_EQ(featureSimilarity(a, 1, b, 1, FeatureSimilarity::NearestSpread), paper);
  EXPECT_NEAR(paper, 0.6, 1e-12);
}

TEST(FeatureSimilarityReadings, ExpectedIsSymmetricToTheLastBit) {
  auto wide = redAndGreen();
  wide.push_back(IntervalVector::point(std::vector<double>{0.3, 0.3, 0.2, 0.2}));
  wide.back().count = 3;
  const std::vector<IntervalVector> other{
      IntervalVector::point(std::vector<double>{0.1, 0.7, 0.1, 0.1}),
      IntervalVector::point(std::vector<double>{0.6, 0.2, 0.1, 0.1})};
  EXPECT_EQ(featureSimilarity(wide, 7, other, 2, FeatureSimilarity::Expected),
            featureSimilarity(other, 2, wide, 7, FeatureSimilarity::Expected));
}

// Two categories positive on different actions disagree: merged, rule 1 would take the first.
TEST(MergeConflict, RefuseDistinctKeepsCategoriesWithDifferentPositivesApart) {
  for (auto conflict : {MergeConflict::Refuse, MergeConflict::RefuseDistinct}) {
    LearnerOptions options = LearnerOptions::reference();
    options.merge_conflict = conflict;
    options.distinct_positives = DistinctPositives::Ignore;
    options.theta_mc = -1.0;  // every pair is similar enough
    Learner learner = make(options);
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kGreenApple), kToyBox, Reward::Positive);
    EXPECT_EQ(learner.categoryCount(), conflict == MergeConflict::Refuse ? 1u : 2u);
  }
}

// A category that only failed joins another only when their features are this alike.
TEST(MergeEvidence, SharedPositiveKeepsFailedObjectsApartUnlessTheyLookTheSame) {
  for (double theta_mn : {1.0, -1.0}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.merge_evidence = MergeEvidence::SharedPositive;
    options.theta_mn = theta_mn;
    options.theta_mc = -1.0;
    Learner learner = make(options);
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kRedBlock), kRubbishBin, Reward::Negative);
    EXPECT_EQ(learner.categoryCount(), theta_mn == 1.0 ? 2u : 1u) << theta_mn;
  }
  LearnerOptions options = LearnerOptions::defaults();
  options.merge_evidence = MergeEvidence::Similarity;
  options.theta_mc = -1.0;
  Learner learner = make(options);
  reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
  reward(learner, values(kRedBlock), kRubbishBin, Reward::Negative);
  EXPECT_EQ(learner.categoryCount(), 1u);
}

TEST(MergeEvidence, SharedPositiveStillMergesWhatTheSupervisorConfirmed) {
  LearnerOptions options = LearnerOptions::defaults();
  options.merge_evidence = MergeEvidence::SharedPositive;
  Learner learner = make(options);
  reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
  reward(learner, values(kGreenApple), kFruitBasket, Reward::Positive);
  EXPECT_EQ(learner.categoryCount(), 1u);  // the paper's merge box: 1/3 >= theta_mc
}

// One lender at 0.367 against two at 0.3 and 0.233: the paper takes the most similar; the
// vote (a wide tau here, so both weak lenders count) takes what the two together say.
TEST(AnalogyRule, EvidenceVotePoolsSeveralSimilarCategories) {
  const std::vector<double> object{1, 0, 0, 0, 0.55, 0.45};
  for (auto rule : {AnalogyRule::MostSimilarLender, AnalogyRule::EvidenceVote}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.analogy_rule = rule;
    options.analogy_tau = 1.0;
    options.theta_mc = 1.0;
    options.delta_aw = 0.0;
    Learner learner = make(options);
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kRedBlock), kToyBox, Reward::Positive);
    reward(learner, {0.9, 0.1, 0, 0, 0, 1}, kToyBox, Reward::Positive);
    const Decision d = learner.perceive(object).value();
    ASSERT_EQ(d.rule, SelectionRule::Analogy);
    if (rule == AnalogyRule::MostSimilarLender) {
      EXPECT_EQ(d.action, kFruitBasket);
      EXPECT_EQ(d.analogy, 1u);
    } else {
      EXPECT_EQ(d.action, kToyBox);
      EXPECT_EQ(d.analogy, 2u);  // the heaviest vote for the chosen action
    }
  }
}

TEST(AnalogyRule, EvidenceVoteCountsFailuresAgainstAnAction) {
  LearnerOptions options = LearnerOptions::defaults();
  options.theta_mc = 1.0;
  options.delta_aw = 0.0;
  Learner learner = make(options);
  reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
  // A near-copy of the new object failed with the fruit basket: it outweighs the red apple.
  reward(learner, {0.6, 0, 0, 0.4, 1, 0}, kFruitBasket, Reward::Negative);
  const Decision d = learner.perceive(std::vector<double>{0.55, 0, 0, 0.45, 1, 0}).value();
  EXPECT_NE(d.action, kFruitBasket);
  EXPECT_NE(d.rule, SelectionRule::Analogy);
}

// Red and green apples in one category; then the supervisor wants green apples elsewhere.
TEST(RepeatedContradiction, OverwriteRepeatedMovesTheObjectsVectorsOut) {
  LearnerOptions options = LearnerOptions::defaults();
  options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
  options.identical_change = IdenticalChange::World;  // on the object itself (D55)
  options.contradiction = Contradiction::OverwriteRepeated;
  options.fit_tie = FitTieRule::MostObjects;  // the merged category keeps getting apples
  Learner learner = make(options);
  for (int i = 0; i < 3; ++i) {
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kGreenApple), kFruitBasket, Reward::Positive);
  }
  ASSERT_EQ(learner.categoryCount(), 1u);
  const CategoryId apples = learner.categoryIds().front();
  reward(learner, values(kGreenApple), kFruitBasket, Reward::Negative);  // splits one off
  ASSERT_EQ(learner.categoryCount(), 2u);
  Decision d = learner.perceive(values(kGreenApple)).value();
  ASSERT_EQ(d.category, apples);
  d.action = kFruitBasket;
  const RewardSummary summary = learner.reward(d, Reward::Negative).value();
  EXPECT_EQ(countEvents(learner, Event::Kind::Relearned), 1u);
  // The red apples stay with their basket; the green ones left with the new wish.
  const Category& reds = *learner.findCategory(apples);
  ASSERT_EQ(reds.features[0].size(), 1u);
  EXPECT_EQ(reds.features[0][0].bounds[0].lower, 1.0);
  EXPECT_EQ(reds.objects, 3);
  EXPECT_EQ(reds.experiences[kFruitBasket], Experience::Positive);
  EXPECT_EQ(reds.contradictions[kFruitBasket], 0u);
  const Category* greens = learner.findCategory(summary.object_category);
  ASSERT_NE(greens, nullptr);
  EXPECT_NE(greens->id, apples);
  EXPECT_EQ(greens->experiences[kFruitBasket], Experience::Negative);
}

TEST(RepeatedContradiction, AConfirmationInBetweenMeansAMisfitNotANewWish) {
  LearnerOptions options = LearnerOptions::defaults();
  options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
  options.identical_change = IdenticalChange::World;  // on the object itself (D55)
  options.contradiction = Contradiction::OverwriteRepeated;
  options.fit_tie = FitTieRule::MostObjects;
  Learner learner = make(options);
  for (int i = 0; i < 3; ++i) {
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kGreenApple), kFruitBasket, Reward::Positive);
  }
  const CategoryId apples = learner.categoryIds().front();
  reward(learner, values(kGreenApple), kFruitBasket, Reward::Negative);
  reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);  // confirmed again
  EXPECT_EQ(learner.findCategory(apples)->contradictions[kFruitBasket], 0u);
  Decision d = learner.perceive(values(kGreenApple)).value();
  ASSERT_EQ(d.category, apples);
  d.action = kFruitBasket;
  ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
  EXPECT_EQ(countEvents(learner, Event::Kind::Relearned), 0u);
  EXPECT_EQ(countEvents(learner, Event::Kind::Split), 1u);
}

TEST(RepeatedContradiction, CountsSurviveTheLearnersState) {
  LearnerOptions options = LearnerOptions::defaults();
  options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
  options.identical_change = IdenticalChange::World;  // on the object itself (D55)
  options.fit_tie = FitTieRule::MostObjects;
  Learner learner = make(options);
  for (int i = 0; i < 3; ++i) {
    reward(learner, values(kRedApple), kFruitBasket, Reward::Positive);
    reward(learner, values(kGreenApple), kFruitBasket, Reward::Positive);
  }
  reward(learner, values(kGreenApple), kFruitBasket, Reward::Negative);
  const LearnerState state = learner.state();
  Learner restored = Learner::fromState(state).value();
  EXPECT_EQ(restored.state(), state);
  EXPECT_EQ(restored.findCategory(learner.categoryIds().front())->contradictions[kFruitBasket], 1u);
}

// A category of one vector per feature, spanning [low, high] per characteristic, that holds
// `objects` objects and has the given experiences.
Category spanCategory(CategoryId id,
                      const std::vector<double>& low,
                      const std::vector<double>& high,
                      std::int64_t objects,
                      const std::vector<Experience>& experiences) {
  const Schema schema = Schema::sortingScenario();
  Category category = Category::fromObject(id, schema, experiences.size(), low);
  std::size_t offset = 0;
  for (auto& vectors : category.features) {
    for (std::size_t c = 0; c < vectors.front().bounds.size(); ++c) {
      vectors.front().bounds[c] = {low[offset + c], high[offset + c]};
    }
    offset += vectors.front().bounds.size();
    vectors.front().count = objects;
  }
  category.objects = objects;
  category.experiences = experiences;
  category.joints.push_back({{0, 0}, objects, {}});
  category.first_seen = 1;  // seen throughout the 150 steps before (decay = unseen)
  category.last_seen = 150;
  return category;
}

// A misperceived object fails where it looked most at home: a red apple seen brown, sent to the
// rubbish bin with the brown apples. Alike as it also is to the blocks, whose colors span every
// hue and whose shapes end just short of its own, it does not join them with feature_merge =
// nearest: merged, they would take in round objects near it from then on (D60).
TEST(FeatureMerge, AFailedObjectJoinsOnlyWhatItLooksMostLike) {
  for (FeatureMerge rule : {FeatureMerge::Nearest, FeatureMerge::Alike}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.feature_merge = rule;
    options.theta_mn = 0.3;  // alike enough to the blocks too
    LearnerState state = make(options).state();
    using E = Experience;
    state.categories = {spanCategory(1, {0, 0, 0, 0, 0, 0.55}, {1, 1, 1, 1, 0.45, 1}, 100,
                                     {E::Positive, E::Negative, E::Negative}),
                        spanCategory(2, {0, 0, 0, 0.6, 0.7, 0}, {0.15, 0.15, 0.15, 1, 1, 0.3}, 50,
                                     {E::Negative, E::Negative, E::Positive})};
    state.next_id = 3;
    state.step = 150;
    Learner learner = Learner::fromState(state).value();
    reward(learner, {0.05, 0.1, 0.06, 0.79, 0.62, 0.38}, kRubbishBin, Reward::Negative);
    const Category& blocks = *learner.findCategory(1);
    if (rule == FeatureMerge::Nearest) {
      EXPECT_EQ(learner.categoryCount(), 3u);
      EXPECT_EQ(blocks.objects, 100);
      EXPECT_EQ(blocks.features[1].front().bounds[0].upper, 0.45);
    } else {
      EXPECT_EQ(learner.categoryCount(), 2u);
      EXPECT_EQ(blocks.objects, 101);
    }
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
