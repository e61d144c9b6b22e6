// The options by which hybridcat's default goes beyond the paper's text (docs/algorithm.md,
// D20-D22, D40, D41, D44, D48), each against the literal reading or the one it refines.

#include <gtest/gtest.h>

#include <vector>

#include "card_objects.h"
#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner make(LearnerOptions options, std::uint64_t seed) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, seed)
      .value();
}

void teach(Learner& learner, const SortingObject& object, ActionId action) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  ASSERT_TRUE(learner.reward(d, Reward::Positive).ok());
}

std::size_t countEvents(const Learner& learner, Event::Kind kind) {
  std::size_t n = 0;
  for (const Event& e : learner.lastEvents()) n += e.kind == kind;
  return n;
}

TEST(AnalogyFrom, NonNegativeLendsAtZeroSimilarity) {
  LearnerOptions options = LearnerOptions::reference();
  options.analogy_from = AnalogyFrom::NonNegative;
  Learner learner = make(options, 3);
  teach(learner, kRedBlock, kToyBox);
  const Decision green_block = learner.perceive(kGreenBlock).value();
  EXPECT_DOUBLE_EQ(green_block.most_similar_similarity, 0.0);
  EXPECT_EQ(green_block.rule, SelectionRule::Analogy);
  EXPECT_EQ(green_block.action, kToyBox);
}

TEST(AnalogyFrom, NonNegativeStillRefusesDissimilar) {
  LearnerOptions options = LearnerOptions::reference();
  options.analogy_from = AnalogyFrom::NonNegative;
  Learner learner = make(options, 3);
  teach(learner, kRedApple, kFruitBasket);
  // A yellow block differs in color and shape: -2/3.
  const Decision yellow_block = learner.perceive(kYellowBlock).value();
  EXPECT_NE(yellow_block.rule, SelectionRule::Analogy);
}

// An object unlike every category (no analogy) is sent to an action no category claims.
TEST(UntriedChoice, UnclaimedFirstAvoidsOtherCategoriesPositives) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    LearnerOptions options = LearnerOptions::reference();
    options.untried_choice = UntriedChoice::UnclaimedFirst;
    Learner learner = make(options, seed);
    teach(learner, kRedApple, kFruitBasket);
    const Decision block = learner.perceive(kYellowBlock).value();
    EXPECT_EQ(block.rule, SelectionRule::Untried);
    EXPECT_NE(block.action, kFruitBasket) << "seed " << seed;
  }
}

TEST(UntriedChoice, UniformSometimesPicksAClaimedAction) {
  int claimed = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Learner learner = make(LearnerOptions::reference(), seed);
    teach(learner, kRedApple, kFruitBasket);
    claimed += learner.perceive(kYellowBlock)->action == kFruitBasket;
  }
  EXPECT_GT(claimed, 0);
}

// A reddish apple unlike every category but two red apples that failed with the toy box and
// the bin: there is no analogy (nothing positive), and every action is unclaimed. Least-failed
// takes the basket, which those alike to it did not rule out; unclaimed-first draws any.
TEST(UntriedChoice, LeastFailedAvoidsWhatAlikeCategoriesFailedWith) {
  const std::vector<double> reddish_apple{0.6, 0.4, 0.0, 0.0, 1.0, 0.0};
  auto decide = [&](UntriedChoice choice, std::uint64_t seed) {
    LearnerOptions options = LearnerOptions::defaults();
    options.untried_choice = choice;
    Learner learner = make(options, seed);
    for (ActionId failed : {kToyBox, kRubbishBin}) {
      Decision d = learner.perceive(kRedApple).value();
      d.action = failed;
      EXPECT_TRUE(learner.reward(d, Reward::Negative).ok());
    }
    return learner.perceive(reddish_apple).value();
  };
  int elsewhere = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Decision least_failed = decide(UntriedChoice::LeastFailed, seed);
    EXPECT_TRUE(least_failed.new_category);
    EXPECT_EQ(least_failed.rule, SelectionRule::Untried);
    EXPECT_EQ(least_failed.action, kFruitBasket) << "seed " << seed;
    elsewhere += decide(UntriedChoice::UnclaimedFirst, seed).action != kFruitBasket;
  }
  EXPECT_GT(elsewhere, 0);
}

// The bin and the toy box failed with a red block, and no category claims them; the basket is
// claimed by a green apple, unlike a red block in both features. Least-failed keeps the
// unclaimed actions first and sends a reddish block to one of the two that failed; evidence-first
// takes the basket, which nothing alike ruled out (D44).
TEST(UntriedChoice, EvidenceFirstWeighsFailuresBeforeTheUnclaimed) {
  const std::vector<double> reddish_block{0.9, 0.1, 0.0, 0.0, 0.0, 1.0};
  auto decide = [&](UntriedChoice choice, std::uint64_t seed) {
    LearnerOptions options = LearnerOptions::defaults();
    options.untried_choice = choice;
    Learner learner = make(options, seed);
    teach(learner, kGreenApple, kFruitBasket);
    for (ActionId failed : {kToyBox, kRubbishBin}) {
      Decision d = learner.perceive(kRedBlock).value();
      d.action = failed;
      EXPECT_TRUE(learner.reward(d, Reward::Negative).ok());
    }
    return learner.perceive(reddish_block).value();
  };
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Decision evidence_first = decide(UntriedChoice::EvidenceFirst, seed);
    EXPECT_TRUE(evidence_first.new_category);
    EXPECT_EQ(evidence_first.rule, SelectionRule::Untried);
    EXPECT_EQ(evidence_first.action, kFruitBasket) << "seed " << seed;
    EXPECT_NE(decide(UntriedChoice::LeastFailed, seed).action, kFruitBasket) << "seed " << seed;
  }
}

// The card-sorting world with its key cards shown: every pile is claimed, and a card that
// shares one feature with each of three key cards is too unlike any for an analogy (-0.25).
// A uniform tie sends it anywhere, the fourth pile included, which nothing it shares names.
// With the hypotheses (D48), each feature heard alone names a pile for it, and the fourth
// pile, which each of them rules out, is never taken; once color has predicted the rewards of
// a few cards, the card goes to the pile of its color.
TEST(UntriedTies, HypothesesSendAnUnlikeCardWhereAFeatureItSharesPoints) {
  auto keyCards = [](LearnerOptions options, std::uint64_t seed) {
    Learner learner = Learner::create(cardSchema(), cardPiles(), options, seed).value();
    for (std::size_t pile = 0; pile < 4; ++pile) {
      Decision d = learner.perceive(card(pile, pile, pile)).value();
      d.action = pile;
      EXPECT_TRUE(learner.reward(d, Reward::Positive).ok());
    }
    return learner;
  };
  const std::vector<double> probe = card(0, 1, 2);  // key card 1's color, 2's form, 3's number
  int fourth_pile_when_uniform = 0, by_color_when_uniform = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    for (const auto ties : {UntriedTies::Uniform, UntriedTies::Hypotheses}) {
      LearnerOptions options = LearnerOptions::defaults();
      options.untried_ties = ties;
      options.theta_mc = 1.0;  // no merges
      Learner learner = keyCards(options, seed);
      const Decision first = learner.perceive(probe).value();
      EXPECT_EQ(first.rule, SelectionRule::Untried);
      // Cards sorted by color, of four symbols, that share at most one feature with the probe.
      for (std::size_t i = 0; i < 12; ++i) {
        const std::size_t color = i % 4, form = (i / 4 + color + 2) % 4;
        Decision d = learner.perceive(card(color, form, 3)).value();
        d.action = color;
        ASSERT_TRUE(learner.reward(d, Reward::Positive).ok());
      }
      const Decision later = learner.perceive(probe).value();
      EXPECT_EQ(later.rule, SelectionRule::Untried) << "seed " << seed;
      if (ties == UntriedTies::Hypotheses) {
        EXPECT_NE(first.action, 3u) << "seed " << seed;
        EXPECT_EQ(later.action, 0u) << "seed " << seed;
      } else {
        fourth_pile_when_uniform += first.action == 3;
        by_color_when_uniform += later.action == 0;
      }
    }
  }
  EXPECT_GT(fourth_pile_when_uniform, 0);
  EXPECT_LT(by_color_when_uniform, 30);
}

// A red apple and a green block, both rewarded for the basket, differ in color and shape:
// merged, the category would admit red blocks and green apples that neither held.
TEST(MergeSpan, OneFeatureRefusesAPairThatDiffersInTwoFeatures) {
  for (MergeSpan span : {MergeSpan::AnyFeatures, MergeSpan::OneFeature}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.merge_span = span;
    options.theta_mc = -1.0;  // every pair reaches the threshold: only merge_span can refuse
    Learner learner = make(options, 2);
    teach(learner, kRedApple, kFruitBasket);
    teach(learner, kGreenBlock, kFruitBasket);
    EXPECT_EQ(learner.categoryCount(), span == MergeSpan::OneFeature ? 2u : 1u);
  }
}

// Two near-identical red apples merge: under `differing` that says nothing about which
// attribute matters and leaves the weights alone; `always` lowers one.
TEST(MergeAdaption, NearIdenticalMergeKeepsWeightsUnderDiffering) {
  const std::vector<double> apple_a{0.9, 0.0, 0.0, 0.1, 0.95, 0.05};
  const std::vector<double> apple_b{0.85, 0.0, 0.05, 0.1, 0.9, 0.1};
  for (MergeAdaption adaption : {MergeAdaption::Always, MergeAdaption::Differing}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.merge_adaption = adaption;
    Learner learner = make(options, 5);
    Decision a = learner.perceive(apple_a).value();
    a.action = kFruitBasket;
    ASSERT_TRUE(learner.reward(a, Reward::Positive).ok());
    Decision b = learner.perceive(apple_b).value();
    ASSERT_TRUE(b.new_category);
    b.action = kFruitBasket;
    const RewardSummary summary = learner.reward(b, Reward::Positive).value();
    ASSERT_EQ(summary.merges, 1u);
    const bool unchanged =
        learner.weights()[0] == 1.0 && learner.weights()[1] == 1.0 && learner.weights()[2] == 1.0;
    EXPECT_EQ(unchanged, adaption == MergeAdaption::Differing);
  }
}

TEST(MergeAdaption, DifferingStillAdaptsWhenColorsDiffer) {
  Learner learner = make(LearnerOptions::defaults(), 5);
  teach(learner, kRedApple, kFruitBasket);
  teach(learner, kGreenApple, kFruitBasket);
  EXPECT_EQ(learner.categoryCount(), 1u);
  EXPECT_LT(learner.weights()[0], 1.0);
}

// A category of one repeated object whose reward flips: the world changed, so the new reward
// replaces the whole experience instead of splitting the object off.
TEST(Contradiction, OverwriteIdenticalResetsACategoryOfOneObject) {
  LearnerOptions options = LearnerOptions::defaults();
  options.world_change_categories = WorldChangeCategories::Keep;  // see WorldChange tests
  Learner learner = make(options, 2);
  Decision first = learner.perceive(kRedApple).value();
  first.action = kToyBox;
  ASSERT_TRUE(learner.reward(first, Reward::Negative).ok());
  Decision second = learner.perceive(kRedApple).value();
  second.action = kFruitBasket;
  ASSERT_TRUE(learner.reward(second, Reward::Positive).ok());
  Decision third = learner.perceive(kRedApple).value();
  third.action = kFruitBasket;
  const RewardSummary summary = learner.reward(third, Reward::Negative).value();
  EXPECT_FALSE(summary.split);
  EXPECT_TRUE(summary.experience_changed);
  ASSERT_EQ(learner.categoryCount(), 1u);
  const Category& category = *learner.findCategory(first.category);
  EXPECT_EQ(category.objects, 3);
  EXPECT_EQ(category.experiences[kFruitBasket], Experience::Negative);
  EXPECT_EQ(category.experiences[kToyBox], Experience::None);  // stale, forgotten
}

// A category holding other objects too still splits the contradicted object off.
TEST(Contradiction, OverwriteIdenticalStillSplitsMixedCategories) {
  Learner learner = make(LearnerOptions::defaults(), 2);
  teach(learner, kRedApple, kFruitBasket);
  teach(learner, kGreenApple, kFruitBasket);  // merges with the red apples
  ASSERT_EQ(learner.categoryCount(), 1u);
  Decision red = learner.perceive(kRedApple).value();
  ASSERT_EQ(red.action, kFruitBasket);
  const RewardSummary summary = learner.reward(red, Reward::Negative).value();
  EXPECT_TRUE(summary.split);
  EXPECT_EQ(learner.categoryCount(), 2u);
}

// The supervisor flips the reward for exactly what it rewarded before: with forget-all every
// other category's experience is stale too and is forgotten; keep-others leaves them alone.
TEST(WorldChange, ForgetAllClearsEveryCategorysExperience) {
  for (WorldChange mode : {WorldChange::ForgetAll, WorldChange::KeepOthers}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
    options.identical_change = IdenticalChange::World;  // on the object itself (D55)
    options.theta_mc = 1.0;  // keep the two objects in categories of their own
    options.world_change = mode;
    Learner learner = make(options, 2);
    teach(learner, kRedApple, kFruitBasket);
    teach(learner, kYellowBlock, kToyBox);
    ASSERT_EQ(learner.categoryCount(), 2u);
    Decision red = learner.perceive(kRedApple).value();
    ASSERT_EQ(red.action, kFruitBasket);
    const RewardSummary summary = learner.reward(red, Reward::Negative).value();
    EXPECT_FALSE(summary.split);
    EXPECT_EQ(countEvents(learner, Event::Kind::WorldChanged),
              mode == WorldChange::ForgetAll ? 1u : 0u);
    Decision block = learner.perceive(kYellowBlock).value();
    const Category& category = *learner.findCategory(block.category);
    if (mode == WorldChange::ForgetAll) {
      EXPECT_EQ(category.experiences[kToyBox], Experience::None);
      EXPECT_NE(block.rule, SelectionRule::OwnExperience);
    } else {
      EXPECT_EQ(category.experiences[kToyBox], Experience::Positive);
      EXPECT_EQ(block.rule, SelectionRule::OwnExperience);
    }
  }
}

// Every category that tried the rewarded action is a witness. Red and green apples both
// belong in the basket: they differ in color, so color loses weight to shape, and the
// experience weight does not move. A red block failing there shares its color with the red
// apple, which found the basket right: color loses again.
TEST(WeightEvidence, EveryWitnessMovesWeightBetweenFeatures) {
  LearnerOptions options = LearnerOptions::defaults();
  options.theta_mc = 1.0;  // keep every object in a category of its own
  options.delta_aw = 0.1;
  options.weight_evidence = WeightEvidence::EveryWitness;
  Learner learner = make(options, 4);
  teach(learner, kRedApple, kFruitBasket);
  teach(learner, kGreenApple, kFruitBasket);
  EXPECT_DOUBLE_EQ(learner.weights()[0], 0.9);
  EXPECT_DOUBLE_EQ(learner.weights()[1], 1.1);
  EXPECT_DOUBLE_EQ(learner.weights()[2], 1.0);

  Decision block = learner.perceive(kRedBlock).value();
  block.action = kFruitBasket;
  ASSERT_TRUE(learner.reward(block, Reward::Negative).ok());
  // Case 3 first (the red apple is the most similar and contradicted; color is most
  // responsible): 0.9 -> 0.8, the others +0.05. Then the red apple as a witness: 0.8 -> 0.7,
  // shape +0.1. The green apple shares nothing with the red block and says nothing.
  EXPECT_NEAR(learner.weights()[0], 0.7, 1e-12);
  EXPECT_NEAR(learner.weights()[1], 1.25, 1e-12);
  EXPECT_NEAR(learner.weights()[2], 1.05, 1e-12);
  std::size_t witnesses = 0;
  for (const Event& e : learner.lastEvents()) {
    if (e.kind == Event::Kind::WeightsAdapted && e.cause == WeightCause::Witness) ++witnesses;
  }
  EXPECT_EQ(witnesses, 1u);
}

// After a world change the feature weights are as stale as the experiences: equalize gives
// every feature their mean, keep leaves them.
TEST(WorldChangeWeights, EqualizeResetsTheFeatureWeightsOnly) {
  for (WorldChangeWeights mode : {WorldChangeWeights::Equalize, WorldChangeWeights::Keep}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
    options.identical_change = IdenticalChange::World;  // on the object itself (D55)
    options.theta_mc = 1.0;
    options.delta_aw = 0.1;
    options.weight_evidence = WeightEvidence::EveryWitness;
    options.world_change_weights = mode;
    Learner learner = make(options, 6);
    teach(learner, kRedApple, kFruitBasket);
    teach(learner, kGreenApple, kFruitBasket);  // color 0.9, shape 1.1
    Decision red = learner.perceive(kRedApple).value();
    ASSERT_EQ(red.rule, SelectionRule::OwnExperience);
    ASSERT_TRUE(learner.reward(red, Reward::Negative).ok());
    ASSERT_EQ(countEvents(learner, Event::Kind::WorldChanged), 1u);
    const auto w = learner.weights();
    if (mode == WorldChangeWeights::Equalize) {
      EXPECT_DOUBLE_EQ(w[0], 1.0);
      EXPECT_DOUBLE_EQ(w[1], 1.0);
    } else {
      EXPECT_DOUBLE_EQ(w[0], 0.9);
      EXPECT_DOUBLE_EQ(w[1], 1.1);
    }
    EXPECT_DOUBLE_EQ(w[2], 1.0);
  }
}

TEST(WeightEvidence, PaperCasesIgnoreWitnesses) {
  LearnerOptions options = LearnerOptions::defaults();
  options.theta_mc = 1.0;
  options.delta_aw = 0.1;
  Learner learner = make(options, 4);
  teach(learner, kRedApple, kFruitBasket);
  teach(learner, kGreenApple, kFruitBasket);
  for (double w : learner.weights()) EXPECT_EQ(w, 1.0);
}

// theta_wc: a contradicted analogy from a category at least theta_wc similar shows that the
// world changed, so with forget-all every other category forgets; theta_wc = 1 leaves that to
// a contradiction on the object itself.
TEST(WorldChange, SimilarContradictionMarksAWorldChange) {
  for (double theta_wc : {0.0, 1.0}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.theta_mc = 1.0;
    options.theta_wc = theta_wc;
    Learner learner = make(options, 5);
    teach(learner, kRedApple, kFruitBasket);
    teach(learner, kYellowBlock, kToyBox);
    Decision green = learner.perceive(kGreenApple).value();
    ASSERT_EQ(green.rule, SelectionRule::Analogy);  // from the red apple, similarity 0
    ASSERT_EQ(green.action, kFruitBasket);
    ASSERT_TRUE(learner.reward(green, Reward::Negative).ok());
    const bool changed = countEvents(learner, Event::Kind::WorldChanged) == 1;
    Decision block = learner.perceive(kYellowBlock).value();
    const Category& category = *learner.findCategory(block.category);
    if (theta_wc == 0.0) {
      EXPECT_TRUE(changed);
      EXPECT_EQ(category.experiences[kToyBox], Experience::None);
    } else {
      EXPECT_FALSE(changed);
      EXPECT_EQ(category.experiences[kToyBox], Experience::Positive);
    }
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
