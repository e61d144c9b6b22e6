// What the learner makes of the categories' predictions (docs/algorithm.md, D36-D38, D46): the
// belief over which features decide (weight_evidence = hypotheses), the evidence that the
// world changed (change_detection = surprise, change_attention) and what a world change does to the
// categories (world_change_categories), and what a world that keeps changing makes of the options
// (volatility).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "card_objects.h"
#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

Learner make(LearnerOptions options, std::uint64_t seed = 7) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, seed)
      .value();
}

// Presents the object, takes `action` and rewards it; returns whether the world changed.
bool act(Learner& learner, const SortingObject& object, ActionId action, Reward reward) {
  Decision d = learner.perceive(object).value();
  d.action = action;
  EXPECT_TRUE(learner.reward(d, reward).ok());
  for (const Event& e : learner.lastEvents()) {
    if (e.kind == Event::Kind::WorldChanged) return true;
  }
  return false;
}

std::size_t countEvents(const Learner& learner, Event::Kind kind) {
  std::size_t n = 0;
  for (const Event& e : learner.lastEvents()) n += e.kind == kind;
  return n;
}

// Red apples and blocks whose redness varies a little, so that no category ever holds nothing
// but the very object (the contradiction of D23 cannot mark the change).
SortingObject redApple(int i) {
  const double red = 0.8 + 0.03 * (i % 6);
  return {red, 1.0 - red, 0, 0, 1, 0};
}
SortingObject redBlock(int i) {
  const double red = 0.95 - 0.03 * (i % 6);
  return {red, 1.0 - red, 0, 0, 0, 1};
}

// A world of red apples in the basket and red blocks in the toy box.
Learner trainedApplesAndBlocks(LearnerOptions options) {
  Learner learner = make(options);
  for (int i = 0; i < 6; ++i) {
    act(learner, redApple(i), kFruitBasket, Reward::Positive);
    act(learner, redBlock(i), kToyBox, Reward::Positive);
  }
  return learner;
}

TEST(WorldChangeCategories, RestartLeavesTheObjectAlone) {
  for (const auto categories : {WorldChangeCategories::Keep, WorldChangeCategories::Restart}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
    options.identical_change = IdenticalChange::World;  // on the object itself (D55)
    options.world_change_categories = categories;
    Learner learner = make(options);
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kBrownApple, kRubbishBin, Reward::Positive);
    act(learner, kRedBlock, kToyBox, Reward::Positive);
    act(learner, kRedBlock, kToyBox, Reward::Positive);
    const std::size_t before = learner.categoryCount();
    ASSERT_EQ(before, 3u);
    // The red blocks now go to the bin: a contradiction on a category of one repeated object.
    ASSERT_TRUE(act(learner, kRedBlock, kToyBox, Reward::Negative));
    if (categories == WorldChangeCategories::Keep) {
      EXPECT_EQ(learner.categoryCount(), before);
      EXPECT_EQ(countEvents(learner, Event::Kind::Removed), 0u);
      for (CategoryId id : learner.categoryIds()) {
        const auto& experiences = learner.findCategory(id)->experiences;
        const bool red_blocks = learner.findCategory(id)->objects == 3;
        EXPECT_EQ(experiences[kFruitBasket], Experience::None);
        EXPECT_EQ(experiences[kRubbishBin], Experience::None);
        EXPECT_EQ(experiences[kToyBox], red_blocks ? Experience::Negative : Experience::None);
      }
    } else {
      ASSERT_EQ(learner.categoryCount(), 1u);
      EXPECT_EQ(countEvents(learner, Event::Kind::Removed), before - 1);
      const Category& left = *learner.findCategory(learner.categoryIds().front());
      EXPECT_EQ(left.objects, 1);
      EXPECT_EQ(left.experiences[kToyBox], Experience::Negative);
    }
  }
}

TEST(WorldChangeCategories, RestartAlsoFollowsAContradictedLender) {
  LearnerOptions options = LearnerOptions::defaults();
  options.theta_wc = 0.5;
  options.change_detection = ChangeDetection::Contradiction;
  Learner learner = make(options);
  act(learner, redApple(0), kFruitBasket, Reward::Positive);
  act(learner, kYellowBlock, kToyBox, Reward::Positive);
  // A redder apple borrows the basket from the first, and the supervisor now says no.
  Decision d = learner.perceive(redApple(5)).value();
  ASSERT_EQ(d.rule, SelectionRule::Analogy);
  ASSERT_EQ(d.action, kFruitBasket);
  ASSERT_GE(d.analogy_similarity, options.theta_wc);
  ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
  EXPECT_EQ(countEvents(learner, Event::Kind::WorldChanged), 1u);
  ASSERT_EQ(learner.categoryCount(), 1u);
  const Category& left = *learner.findCategory(learner.categoryIds().front());
  EXPECT_EQ(left.objects, 1);
  EXPECT_EQ(left.experiences[kFruitBasket], Experience::Negative);
}

TEST(ChangeDetection, SurpriseNoticesWhatAlikeCategoriesPredictedWrongly) {
  for (const auto detection : {ChangeDetection::Contradiction, ChangeDetection::Surprise}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.change_detection = detection;
    Learner learner = trainedApplesAndBlocks(options);
    // Everything red now goes to the bin; the learner keeps sending it where it went before.
    int failures = 0;
    bool changed = false;
    for (int i = 0; i < 4 && !changed; ++i) {
      const SortingObject object = i % 2 ? redBlock(i) : redApple(i);
      Decision d = learner.perceive(object).value();
      ASSERT_EQ(d.rule, SelectionRule::OwnExperience);
      ASSERT_EQ(d.action, i % 2 ? kToyBox : kFruitBasket);
      ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
      ++failures;
      changed = countEvents(learner, Event::Kind::WorldChanged) > 0;
    }
    if (detection == ChangeDetection::Surprise) {
      // Two categories of six objects each, confidently wrong one after the other: odds of
      // 99 to 1 (change_hazard 0.01) take three such failures.
      EXPECT_TRUE(changed);
      EXPECT_LE(failures, 3);
    } else {
      EXPECT_FALSE(changed);  // each category splits its misfit off (D34 relearns it later)
    }
  }
}

// Cards of four colors, four forms and four numbers, sorted into four piles by color; then the
// rule turns to form, as in the card sorting test. No card is shown twice, so in the weighted
// features (which the paper's cases barely move) a category is alike to a new card in two of
// its three features at most and says about a thirtieth of what its objects would of themselves.
// Scored by how well each set of features predicted the rewards, color alone has predicted
// every one, and the categories of the card's color predict its pile in full
// (docs/algorithm.md, D46).
TEST(ChangeDetection, HypothesesHearTheCategoriesAlikeInTheDecidingFeature) {
  std::array<int, 2> failures{};
  for (const auto attention : {ChangeAttention::Weights, ChangeAttention::Hypotheses}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.change_attention = attention;
    options.theta_mc = 1.0;  // no merges: every card keeps a category of its own
    Learner learner = Learner::create(cardSchema(), cardPiles(), options, 7).value();
    // Each color with each form twice, each time with another number.
    for (std::size_t i = 0; i < 32; ++i) {
      const std::size_t color = i % 4, form = (i / 4 + color) % 4;
      const std::size_t number = (i / 4 + 2 * color + 1 + i / 16) % 4;
      Decision d = learner.perceive(card(color, form, number)).value();
      d.action = color;
      ASSERT_TRUE(learner.reward(d, Reward::Positive).ok());
    }
    // Now form decides: a card sorted by its color fails.
    int& failed = failures[attention == ChangeAttention::Hypotheses];
    bool changed = false;
    for (std::size_t i = 0; i < 8 && !changed; ++i) {
      // Its color and form were seen together before, with other numbers.
      const std::size_t color = i % 4, form = (color + 1 + i / 4) % 4,
                        number = (2 * color + i / 4) % 4;
      Decision d = learner.perceive(card(color, form, number)).value();
      d.action = color;
      ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
      ++failed;
      changed = countEvents(learner, Event::Kind::WorldChanged) > 0;
    }
    if (attention == ChangeAttention::Hypotheses) {
      EXPECT_TRUE(changed);
    }
  }
  EXPECT_LE(failures[1], 3);
  EXPECT_GT(failures[0], failures[1] + 2);
}

// After 32 cards sorted by color, form decides. The learner, unsure, tries piles the cards'
// colors do not name, and their failures are what the color rule foretold. Had the rule
// changed they would have been as likely: three piles in four are wrong for a card in any
// world. Weighed against either reward as likely (even-odds), each such failure counts against
// a change and hides it; weighed against one right pile (D47), it barely counts.
TEST(ChangeDetection, AFailureTheOldRuleForetoldDoesNotHideAChange) {
  std::array<int, 2> rewards_to_notice{};
  for (const auto alternative : {ChangeAlternative::EvenOdds, ChangeAlternative::OneRightAction}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.change_alternative = alternative;
    options.theta_mc = 1.0;  // no merges: every card keeps a category of its own
    Learner learner = Learner::create(cardSchema(), cardPiles(), options, 7).value();
    for (std::size_t i = 0; i < 32; ++i) {
      const std::size_t color = i % 4, form = (i / 4 + color) % 4;
      const std::size_t number = (i / 4 + 2 * color + 1 + i / 16) % 4;
      Decision d = learner.perceive(card(color, form, number)).value();
      d.action = color;
      ASSERT_TRUE(learner.reward(d, Reward::Positive).ok());
    }
    ASSERT_EQ(learner.state().change_evidence, 0.0);
    int& rewards = rewards_to_notice[alternative == ChangeAlternative::OneRightAction];
    bool changed = false;
    for (std::size_t i = 0; i < 12 && !changed; ++i) {
      const std::size_t color = i % 4, form = (color + 1 + i / 4) % 4,
                        number = (2 * color + i / 4) % 4;
      Decision d = learner.perceive(card(color, form, number)).value();
      // Every other card goes to its color's pile, the others to a pile neither its color
      // nor its form names; both fail.
      const bool by_color = i % 2 == 0;
      d.action = by_color ? color : (color + 2) % 4 == form ? (color + 3) % 4 : (color + 2) % 4;
      ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
      ++rewards;
      changed = countEvents(learner, Event::Kind::WorldChanged) > 0;
    }
    if (alternative == ChangeAlternative::OneRightAction) {
      EXPECT_TRUE(changed);
    }
  }
  EXPECT_LT(rewards_to_notice[1], rewards_to_notice[0]);
}

// Five bins, and objects that fail in one bin after another before any is rewarded: no
// category has anything to say about where they go. With the witnesses' half count even (D37)
// each failure is likelier as a changed world's (4 in 5) than as the witnesses' (1 in 2), and
// the tenth of them is taken for a change of the rules that nobody has yet been taught. With
// the half count as a changed world's (D49), no witness is no evidence.
TEST(ChangeDetection, FailuresThatNoCategoryForetoldAreNoEvidence) {
  const ActionSet bins =
      ActionSet::create({"fruit-basket", "rubbish-bin", "red-box", "green-box", "yellow-box"})
          .value();
  struct Try {
    SortingObject object;
    ActionId bin;
  };
  // The first ten objects and bins of one five-actions stream in which the default noticed a
  // change that had not happened.
  const std::array<Try, 10> tries{{{kBrownApple, 3},
                                   {kRedApple, 2},
                                   {kRedBlock, 3},
                                   {kBrownApple, 0},
                                   {kRedBlock, 0},
                                   {kRedBlock, 4},
                                   {kGreenApple, 1},
                                   {kGreenBlock, 2},
                                   {kBrownApple, 4},
                                   {kRedBlock, 1}}};
  for (const auto prior : {WitnessPrior::Even, WitnessPrior::Alternative}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.witness_prior = prior;
    Learner learner = Learner::create(Schema::sortingScenario(), bins, options, 7).value();
    for (const Try& t : tries) {
      Decision d = learner.perceive(t.object).value();
      d.action = t.bin;
      ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
    }
    EXPECT_EQ(learner.worldChanges(), prior == WitnessPrior::Even ? 1u : 0u);
    if (prior == WitnessPrior::Alternative) {
      EXPECT_EQ(learner.state().change_evidence, 0.0);
    }
  }
}

TEST(ChangeDetection, ConfirmedPredictionsRaiseNoAlarm) {
  const Learner trained = trainedApplesAndBlocks(LearnerOptions::defaults());
  Learner learner = trained;
  for (int i = 0; i < 20; ++i) {
    EXPECT_FALSE(act(learner, redApple(i), kFruitBasket, Reward::Positive));
    EXPECT_FALSE(act(learner, redBlock(i), kToyBox, Reward::Positive));
  }
  EXPECT_EQ(learner.state().change_evidence, 0.0);
  EXPECT_EQ(learner.categoryCount(), trained.categoryCount());
}

TEST(ChangeDetection, ContradictionReadingKeepsNoEvidence) {
  LearnerOptions options = LearnerOptions::defaults();
  options.change_detection = ChangeDetection::Contradiction;
  options.untried_ties = UntriedTies::Uniform;  // which scores the hypotheses too
  const Learner learner = trainedApplesAndBlocks(options);
  const LearnerState state = learner.state();
  EXPECT_TRUE(state.hypothesis_scores.empty());
  EXPECT_EQ(state.change_evidence, 0.0);
}

// Color decides (red to the basket, green to the toy box, whatever the shape): the belief
// moves the feature weights to color within a few rewards, where the paper's cases barely
// move them.
TEST(WeightEvidence, HypothesesFindTheDecidingFeature) {
  const std::array<std::pair<SortingObject, ActionId>, 4> world{{{kRedApple, kFruitBasket},
                                                                 {kGreenBlock, kToyBox},
                                                                 {kRedBlock, kFruitBasket},
                                                                 {kGreenApple, kToyBox}}};
  for (const auto evidence : {WeightEvidence::PaperCases, WeightEvidence::Hypotheses}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.weight_evidence = evidence;
    options.theta_mc = 1.0;  // no merges: only the weights can generalise
    Learner learner = make(options);
    for (int round = 0; round < 3; ++round) {
      for (const auto& [object, action] : world) act(learner, object, action, Reward::Positive);
    }
    const double color = learner.weights()[0], shape = learner.weights()[1];
    EXPECT_DOUBLE_EQ(color + shape + learner.weights()[2], 3.0);
    if (evidence == WeightEvidence::Hypotheses) {
      EXPECT_GT(color, 1.5);
      EXPECT_LT(shape, 0.5);
      EXPECT_EQ(learner.weights()[2], 1.0);  // the experience weight is not a feature
    } else {
      EXPECT_LT(color - shape, 0.5);
    }
  }
}

TEST(WeightEvidence, HypothesesKeepBothFeaturesWhenBothDecide) {
  LearnerOptions options = LearnerOptions::defaults();
  options.weight_evidence = WeightEvidence::Hypotheses;
  options.theta_mc = 1.0;
  Learner learner = make(options);
  // The paper's map: neither color nor shape alone tells the basket from the bin or box.
  for (int round = 0; round < 3; ++round) {
    act(learner, kRedApple, kFruitBasket, Reward::Positive);
    act(learner, kBrownApple, kRubbishBin, Reward::Positive);
    act(learner, kRedBlock, kToyBox, Reward::Positive);
    act(learner, kGreenApple, kFruitBasket, Reward::Positive);
  }
  EXPECT_GT(learner.weights()[0], 0.5);
  EXPECT_GT(learner.weights()[1], 0.5);
}

TEST(ChangeDetection, EvidenceSurvivesTheState) {
  LearnerOptions options = LearnerOptions::defaults();
  options.weight_evidence = WeightEvidence::Hypotheses;
  Learner learner = trainedApplesAndBlocks(options);
  Decision d = learner.perceive(redApple(2)).value();
  ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());  // evidence, not yet a change
  const LearnerState state = learner.state();
  ASSERT_FALSE(state.hypothesis_scores.empty());
  ASSERT_GT(state.change_evidence, 0.0);
  Learner restored = Learner::fromState(state).value();
  EXPECT_EQ(restored.state(), state);
  for (int i = 0; i < 10; ++i) {
    const SortingObject object = i % 2 ? redBlock(i) : redApple(i);
    Decision a = learner.perceive(object).value();
    Decision b = restored.perceive(object).value();
    ASSERT_EQ(a, b);
    ASSERT_TRUE(learner.reward(a, Reward::Negative).ok());
    ASSERT_TRUE(restored.reward(b, Reward::Negative).ok());
  }
  EXPECT_EQ(restored.state(), learner.state());
}

TEST(ChangeDetection, DamagedEvidenceIsRefused) {
  LearnerOptions options = LearnerOptions::defaults();
  options.weight_evidence = WeightEvidence::Hypotheses;
  const LearnerState good = trainedApplesAndBlocks(options).state();
  ASSERT_EQ(good.hypothesis_scores.size(), 3u);  // color, shape, both
  LearnerState positive = good;
  positive.hypothesis_scores[0] = 0.5;
  EXPECT_FALSE(Learner::fromState(positive).ok());
  LearnerState short_list = good;
  short_list.hypothesis_scores.pop_back();
  const auto refused = Learner::fromState(short_list);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("hypothesis scores"), std::string::npos);
  LearnerState negative = good;
  negative.change_evidence = -1.0;
  EXPECT_FALSE(Learner::fromState(negative).ok());
}

// The defaults with every reward believed: a single contradiction on the object itself is news
// of a changed world (D51 doubts it, D55 leaves the world to the change detector).
LearnerOptions believing() {
  LearnerOptions options = LearnerOptions::defaults();
  options.lapses = Lapses::Believe;
  options.identical_change = IdenticalChange::World;
  return options;
}

// Contradicts the red blocks' bin twice: two world changes, each on the very object (D23).
void changeTheRedBlocksTwice(Learner& learner) {
  act(learner, kRedBlock, kToyBox, Reward::Positive);
  ASSERT_TRUE(act(learner, kRedBlock, kToyBox, Reward::Negative));
  ASSERT_TRUE(act(learner, kRedBlock, kToyBox, Reward::Positive));
}

TEST(Volatility, ASecondWorldChangeMakesTheLearnerRelearn) {
  for (const auto volatility : {Volatility::Ignore, Volatility::Relearn}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
    options.identical_change = IdenticalChange::World;  // on the object itself (D55)
    options.volatility = volatility;
    Learner learner = make(options);
    changeTheRedBlocksTwice(learner);
    EXPECT_EQ(learner.worldChanges(), 2u);
    EXPECT_EQ(learner.state().world_changes, 2u);
    const LearnerOptions active = learner.activeOptions();
    // Two red apples a little apart, both rewarded in the basket: alike enough to merge at
    // the default's theta_mc, but a volatile world keeps them apart.
    act(learner, redApple(0), kFruitBasket, Reward::Positive);
    act(learner, redApple(3), kFruitBasket, Reward::Positive);
    if (volatility == Volatility::Ignore) {
      EXPECT_EQ(active, options);
      EXPECT_EQ(learner.categoryCount(), 2u);
    } else {
      const LearnerOptions relearning = LearnerOptions::relearning();
      EXPECT_EQ(active.theta_mc, relearning.theta_mc);
      EXPECT_EQ(active.delta_aw, relearning.delta_aw);
      EXPECT_EQ(active.theta_wc, relearning.theta_wc);
      EXPECT_EQ(active.weight_evidence, WeightEvidence::EveryWitness);
      EXPECT_EQ(learner.options(), options);  // what was configured stays as it was
      EXPECT_EQ(learner.categoryCount(), 3u);
    }
  }
}

// D50: a change noticed at the second object shows a supervisor who changes the rules often;
// without volatile_hazard only the count of volatile_after decides, and one change is not
// enough.
TEST(Volatility, AChangeSoonAfterTheStartShowsAVolatileWorld) {
  for (const double volatile_hazard : {0.0, 0.05}) {
    LearnerOptions options = LearnerOptions::defaults();
    options.lapses = Lapses::Believe;  // a single contradiction is news (D51 doubts it)
    options.identical_change = IdenticalChange::World;  // on the object itself (D55)
    options.volatile_hazard = volatile_hazard;
    Learner learner = make(options);
    act(learner, kRedBlock, kToyBox, Reward::Positive);
    ASSERT_TRUE(act(learner, kRedBlock, kToyBox, Reward::Negative));
    EXPECT_EQ(learner.worldChanges(), 1u);
    if (volatile_hazard == 0.0) {
      EXPECT_EQ(learner.activeOptions(), learner.options());
      EXPECT_EQ(learner.state().volatility_evidence, 0.0);
      continue;
    }
    // Two objects that favour a stable world a little, one change that favours a volatile one.
    const double evidence = 2.0 * std::log(0.95 / 0.99) + std::log(0.05 / 0.01);
    EXPECT_NEAR(learner.state().volatility_evidence, evidence, 1e-12);
    EXPECT_EQ(learner.activeOptions().theta_mc, LearnerOptions::relearning().theta_mc);
    // A volatile world stays one, however long its rules then hold.
    for (int i = 0; i < 100; ++i) act(learner, kRedBlock, kToyBox, Reward::Positive);
    EXPECT_EQ(learner.activeOptions().theta_mc, LearnerOptions::relearning().theta_mc);
    EXPECT_NEAR(learner.state().volatility_evidence, evidence, 1e-12);
  }
}

// One rearrangement after a long stable run: the objects before it outweigh the change.
TEST(Volatility, OneChangeAfterALongStableRunIsNotYetVolatile) {
  Learner learner = make(LearnerOptions::defaults());
  for (int i = 0; i < 60; ++i) act(learner, kRedBlock, kToyBox, Reward::Positive);
  for (int i = 0; i < 10 && learner.worldChanges() == 0; ++i) {
    act(learner, kRedBlock, kToyBox, Reward::Negative);
  }
  ASSERT_EQ(learner.worldChanges(), 1u);
  EXPECT_LT(learner.state().volatility_evidence, 0.0);
  EXPECT_EQ(learner.activeOptions(), learner.options());
}

TEST(Volatility, TheCountSurvivesTheState) {
  Learner learner = make(believing());
  changeTheRedBlocksTwice(learner);
  Learner restored = Learner::fromState(learner.state()).value();
  EXPECT_EQ(restored.worldChanges(), 2u);
  EXPECT_EQ(restored.activeOptions(), learner.activeOptions());
  for (int i = 0; i < 4; ++i) {
    const Decision original = learner.perceive(redApple(i)).value();
    const Decision copy = restored.perceive(redApple(i)).value();
    EXPECT_EQ(original.action, copy.action);
    ASSERT_TRUE(learner.reward(original, Reward::Positive).ok());
    ASSERT_TRUE(restored.reward(copy, Reward::Positive).ok());
    EXPECT_EQ(restored.state(), learner.state());
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
