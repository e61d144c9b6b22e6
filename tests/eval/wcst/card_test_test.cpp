// The card sorting test: deck, examiner rules, agents and scoring. The scoring examples are the
// hand-worked examples of docs/wcst.md.

#include "hybridcat/eval/wcst/card_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hybridcat::eval::wcst {
namespace {

Card card(int color, int form, int number) {
  return Card{{static_cast<std::uint8_t>(color), static_cast<std::uint8_t>(form),
               static_cast<std::uint8_t>(number)}};
}

Trial trial(Card c, std::size_t pile, Dimension rule, std::size_t category) {
  return Trial{c, pile, rule, correctPile(c, rule) == pile, category};
}

TEST(WcstDeck, PaperDeckIsSixtyCardsWithoutKeyCards) {
  const auto deck = allCards(true);
  EXPECT_EQ(deck.size(), 60u);
  for (std::size_t pile = 0; pile < kPileCount; ++pile) {
    EXPECT_EQ(std::count(deck.begin(), deck.end(), keyCard(pile)), 0);
  }
  EXPECT_EQ(allCards(false).size(), 64u);
  EXPECT_EQ(describe(keyCard(1)), "2 green stars");
  EXPECT_EQ(describe(keyCard(0)), "1 red triangle");
}

TEST(WcstDeck, MatchingDimensionsAndFeatures) {
  const Card c = card(1, 1, 3);  // four green stars
  EXPECT_EQ(matchingDimensions(c, 1), (std::vector<Dimension>{Dimension::Color, Dimension::Form}));
  EXPECT_EQ(matchingDimensions(c, 3), (std::vector<Dimension>{Dimension::Number}));
  EXPECT_TRUE(matchingDimensions(c, 0).empty());
  const auto features = cardFeatures(c);
  EXPECT_EQ(features, (std::vector<double>{0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1}));
  EXPECT_TRUE(cardSchema().validateObject(features).ok());
}

TEST(WcstExaminer, RuleChangesAfterFiveInARowAndCycles) {
  Examiner examiner(Protocol::paper(), 3);
  std::vector<Dimension> rules;
  for (int i = 0; i < 15; ++i) {
    const Card c = examiner.nextCard();
    rules.push_back(examiner.rule());
    EXPECT_TRUE(examiner.sort(correctPile(c, examiner.rule())));
  }
  EXPECT_EQ(rules[4], Dimension::Color);
  EXPECT_EQ(rules[5], Dimension::Form);
  EXPECT_EQ(rules[10], Dimension::Number);
  EXPECT_EQ(examiner.rule(), Dimension::Color);  // after number comes color again
  EXPECT_EQ(examiner.categoriesCompleted(), 3u);
}

TEST(WcstExaminer, AnErrorResetsTheRun) {
  Examiner examiner(Protocol::paper(), 3);
  for (int i = 0; i < 4; ++i) {
    const Card c = examiner.nextCard();
    examiner.sort(correctPile(c, examiner.rule()));
  }
  const Card c = examiner.nextCard();
  EXPECT_FALSE(examiner.sort((correctPile(c, Dimension::Color) + 1) % 4));
  EXPECT_EQ(examiner.correctInARow(), 0u);
  EXPECT_EQ(examiner.rule(), Dimension::Color);
}

TEST(WcstExaminer, EndsAfterNineCategories) {
  Examiner examiner(Protocol::paper(), 5);
  while (examiner.running()) {
    const Card c = examiner.nextCard();
    examiner.sort(correctPile(c, examiner.rule()));
  }
  EXPECT_EQ(examiner.categoriesCompleted(), 9u);
  EXPECT_EQ(examiner.cardsDealt(), 45u);
}

TEST(WcstExaminer, ReshufflesEverySixtyCardsAndStopsAtTheCap) {
  Protocol protocol = Protocol::paper();
  protocol.card_cap = 180;
  Examiner examiner(protocol, 9);
  std::vector<Card> dealt;
  while (examiner.running()) {
    dealt.push_back(examiner.nextCard());
    examiner.sort(4);  // never a pile: never correct
  }
  ASSERT_EQ(dealt.size(), 180u);
  for (std::size_t pass = 0; pass < 3; ++pass) {
    std::set<std::array<std::uint8_t, 3>> seen;
    for (std::size_t i = 0; i < 60; ++i) seen.insert(dealt[pass * 60 + i].value);
    EXPECT_EQ(seen.size(), 60u) << "pass " << pass;  // every card once per pass
  }
  EXPECT_FALSE(std::equal(dealt.begin(), dealt.begin() + 60, dealt.begin() + 60));
}

TEST(WcstExaminer, StandardProtocolIsTwoPacksOfSixtyFour) {
  Examiner examiner(Protocol::standard(), 1);
  std::size_t cards = 0;
  while (examiner.running()) {
    examiner.nextCard();
    examiner.sort(4);
    ++cards;
  }
  EXPECT_EQ(cards, 128u);
  EXPECT_EQ(Protocol::standard().run_length, 10u);
  EXPECT_EQ(Protocol::standard().categories, 6u);
}

// docs/wcst.md, example 1: the first unambiguous error of the first category sets the
// principle; an ambiguous response needs perseverative neighbours on both sides.
TEST(WcstScoring, Example1FirstCategory) {
  const std::vector<Trial> trials = {
      trial(card(1, 0, 2), 0, Dimension::Color, 0),  // form only: error, sets PP = form
      trial(card(2, 1, 0), 1, Dimension::Color, 0),  // form only: error, perseverative
      trial(card(3, 2, 1), 3, Dimension::Color, 0),  // color only: correct
      trial(card(0, 3, 3), 3, Dimension::Color, 0),  // form and number: error, not sandwiched
  };
  const Score s = scoreTest(trials, 5, 9);
  EXPECT_EQ(s.errors, 3u);
  EXPECT_EQ(s.perseverative, (std::vector<std::uint8_t>{0, 1, 0, 0}));
  EXPECT_EQ(s.perseverative_responses, 1u);
  EXPECT_EQ(s.perseverative_errors, 1u);
  EXPECT_EQ(s.nonperseverative_errors, 2u);
  EXPECT_EQ(s.simple_perseverative_errors, 0u);  // no previous category
  EXPECT_EQ(s.categories_completed, 0u);
  EXPECT_FALSE(s.trials_to_first_category);
}

// Example 2: after a category the previous rule is the principle; the sandwich rule.
TEST(WcstScoring, Example2SandwichRule) {
  const std::vector<Trial> trials = {
      trial(card(0, 1, 2), 0, Dimension::Color, 0),
      trial(card(1, 2, 3), 1, Dimension::Color, 0),  // completes color (run length 2)
      trial(card(2, 0, 1), 2, Dimension::Form, 1),   // color only: perseverative error
      trial(card(3, 3, 0), 3, Dimension::Form, 1),   // color and form: correct, sandwiched
      trial(card(1, 2, 0), 1, Dimension::Form, 1),   // color only: perseverative error
      trial(card(0, 1, 3), 1, Dimension::Form, 1),
      trial(card(2, 3, 1), 3, Dimension::Form, 1),  // completes form
  };
  const Score s = scoreTest(trials, 2, 9);
  EXPECT_EQ(s.cards, 7u);
  EXPECT_EQ(s.categories_completed, 2u);
  EXPECT_EQ(s.trials_to_first_category, 2u);
  EXPECT_EQ(s.errors, 2u);
  EXPECT_EQ(s.perseverative, (std::vector<std::uint8_t>{0, 0, 1, 1, 1, 0, 0}));
  EXPECT_EQ(s.perseverative_responses, 3u);
  EXPECT_EQ(s.perseverative_errors, 2u);
  EXPECT_EQ(s.simple_perseverative_responses, 3u);
  EXPECT_EQ(s.simple_perseverative_errors, 2u);
}

// Example 3: three unambiguous errors in a row to a new dimension switch the principle; the
// first of them is not perseverative, the second and third are.
TEST(WcstScoring, Example3PrincipleSwitch) {
  const std::vector<Trial> trials = {
      trial(card(0, 1, 2), 0, Dimension::Color, 0),
      trial(card(1, 2, 3), 1, Dimension::Color, 0),  // completes color
      trial(card(0, 1, 2), 2, Dimension::Form, 1),   // number: streak 1
      trial(card(1, 3, 0), 0, Dimension::Form, 1),   // number: streak 2
      trial(card(3, 0, 1), 1, Dimension::Form, 1),   // number: streak 3, PP = number
      trial(card(2, 2, 3), 3, Dimension::Form, 1),   // number: perseverative
      trial(card(0, 2, 3), 0, Dimension::Form, 1),   // color, no longer the principle
  };
  const Score s = scoreTest(trials, 2, 9);
  EXPECT_EQ(s.errors, 5u);
  EXPECT_EQ(s.perseverative, (std::vector<std::uint8_t>{0, 0, 0, 1, 1, 1, 0}));
  EXPECT_EQ(s.perseverative_errors, 3u);
  EXPECT_EQ(s.simple_perseverative_errors, 1u);
}

TEST(WcstScoring, FailureToMaintainSet) {
  std::vector<Trial> trials;
  for (int i = 0; i < 6; ++i) trials.push_back(trial(card(1, 2, 3), 1, Dimension::Color, 0));
  trials.push_back(trial(card(1, 2, 3), 2, Dimension::Color, 0));  // error after six correct
  for (int i = 0; i < 3; ++i) trials.push_back(trial(card(1, 2, 3), 1, Dimension::Color, 0));
  trials.push_back(trial(card(1, 2, 3), 2, Dimension::Color, 0));  // after three: no failure
  const Score s = scoreTest(trials, 10, 6);
  EXPECT_EQ(s.failures_to_maintain_set, 1u);
  EXPECT_EQ(s.errors, 2u);
}

TEST(WcstAgents, IdealObserverFindsTheRuleFromConsistency) {
  IdealObserver ideal(5, 1);
  // Sorting four green stars (1,1,3) on pile 1 and being told "wrong" rules out color and form.
  ASSERT_TRUE(ideal.feedback(card(1, 1, 3), 1, false).ok());
  EXPECT_DOUBLE_EQ(ideal.belief()[2], 1.0);
  EXPECT_EQ(ideal.choose(card(0, 2, 1)), 1u);  // sorts by number
}

TEST(WcstAgents, IdealObserverExpectsAChangeAfterTheCriterion) {
  IdealObserver ideal(2, 1);
  ASSERT_TRUE(ideal.feedback(card(1, 2, 3), 1, true).ok());  // only color: rule is color
  EXPECT_DOUBLE_EQ(ideal.belief()[0], 1.0);
  ASSERT_TRUE(ideal.feedback(card(2, 3, 0), 2, true).ok());  // second in a row: rule changes
  EXPECT_DOUBLE_EQ(ideal.belief()[0], 0.0);
  EXPECT_DOUBLE_EQ(ideal.belief()[1], 0.5);
  EXPECT_DOUBLE_EQ(ideal.belief()[2], 0.5);
}

TEST(WcstTests, AgentsSeeTheSameDeckForTheSameSeed) {
  TestOptions options;
  options.agent = AgentKind::Random;
  const auto random = runTest(options, 4).value();
  options.agent = AgentKind::Ideal;
  const auto ideal = runTest(options, 4).value();
  const std::size_t n = std::min(random.trials.size(), ideal.trials.size());
  ASSERT_GT(n, 10u);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(random.trials[i].card, ideal.trials[i].card);
  EXPECT_TRUE(ideal.score.completed);
  EXPECT_GE(ideal.score.cards, 45u);
}

TEST(WcstTests, SameResultsWhateverTheThreadCount) {
  TestOptions options;
  options.keep_trials = false;
  options.learner.theta_mc = 1.0;
  const auto one = runTests(options, 1, 8, 1).value();
  const auto two = runTests(options, 1, 8, 2).value();
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].score.cards, two[i].score.cards);
    EXPECT_EQ(one[i].score.perseverative_errors, two[i].score.perseverative_errors);
  }
}

TEST(WcstTests, LearnerCompletesWhenOnlyIdenticalCardsMerge) {
  TestOptions options;
  options.keep_trials = false;
  options.learner.theta_mc = 1.0;
  const auto tests = runTests(options, 1, 20, 0).value();
  const WcstSummary summary = summarise(tests);
  EXPECT_EQ(summary.completed_fraction, 1.0);
  EXPECT_EQ(summary.categories_completed.median, 9.0);
}

TEST(WcstTests, KeyCardsAreShownToTheLearnerBeforeTheFirstCard) {
  const auto options = knowledge::LearnerOptions::relearning();
  auto shown = makeAgent(AgentKind::Learner, options, 5, 1, KeyCards::Shown).value();
  EXPECT_EQ(shown->categories(), 4u);
  auto hidden = makeAgent(AgentKind::Learner, options, 5, 1, KeyCards::Hidden).value();
  EXPECT_EQ(hidden->categories(), 0u);
  EXPECT_EQ(fromString<KeyCards>("shown").value(), KeyCards::Shown);
  EXPECT_FALSE(fromString<KeyCards>("visible").ok());
}

// The paper's observation: just before a rule change the sorting feature's weight is the
// highest. The first rule is color.
TEST(WcstTests, RelearningColorWeightIsHighestWhenTheFirstRuleIsComplete) {
  TestOptions options;
  options.learner = knowledge::LearnerOptions::relearning();
  const auto record = runTest(options, 3).value();
  const std::size_t first = record.score.trials_to_first_category.value();
  ASSERT_GE(record.weights.size(), first);
  const auto& at_change = record.weights[first - 1];
  EXPECT_GT(at_change[0], at_change[1]);  // color above form
  EXPECT_GT(at_change[0], at_change[2]);  // and above number
}

// The trace's "change noticed": one mark per card, none before the first rule change (the
// rule is what the learner first learns), at least one after it, and none from an agent that
// has no notion of a change.
TEST(WcstTests, TheRecordMarksTheCardsAtWhichTheLearnerNoticedAChange) {
  TestOptions options;
  options.learner = knowledge::LearnerOptions::relearning();
  const auto record = runTest(options, 3).value();
  ASSERT_EQ(record.noticed_change.size(), record.trials.size());
  const auto first = static_cast<std::ptrdiff_t>(record.score.trials_to_first_category.value());
  const auto rule_change = record.noticed_change.begin() + first;
  EXPECT_EQ(std::count(record.noticed_change.begin(), rule_change, 1), 0);
  EXPECT_GT(std::count(rule_change, record.noticed_change.end(), 1), 0);
  options.agent = AgentKind::Random;
  const auto random = runTest(options, 3).value();
  EXPECT_EQ(std::count(random.noticed_change.begin(), random.noticed_change.end(), 1), 0);
  EXPECT_EQ(random.noticed_change.size(), random.trials.size());
}

// What the relearning configuration buys on the paper protocol, each piece measured against
// the default with only identical cards merging (docs/results.md has the 1000-test figures).
TEST(WcstTests, RelearningNeedsFarFewerCardsThanTheDefault) {
  TestOptions options;
  options.keep_trials = false;
  options.learner = knowledge::LearnerOptions::relearning();
  const WcstSummary relearning = summarise(runTests(options, 1, 40, 0).value());
  options.learner = knowledge::LearnerOptions::defaults();
  options.learner.theta_mc = 1.0;
  options.key_cards = KeyCards::Hidden;
  const WcstSummary plain = summarise(runTests(options, 1, 40, 0).value());
  EXPECT_EQ(relearning.completed_fraction, 1.0);
  EXPECT_LT(relearning.cards.median * 2.5, plain.cards.median);
  EXPECT_LT(relearning.perseverative_errors.median * 2.0, plain.perseverative_errors.median);

  // The key cards are what lets the weights decide the pile of an unseen card.
  options.learner = knowledge::LearnerOptions::relearning();
  const WcstSummary unseen_keys = summarise(runTests(options, 1, 40, 0).value());
  EXPECT_LT(relearning.cards.median * 1.5, unseen_keys.cards.median);
}

TEST(CardTest, TheSummaryOfTestsAsTheyEndIsTheSummaryOfTheirRecords) {
  TestOptions options;
  options.keep_trials = false;
  options.agent = AgentKind::Random;  // quick: a batch and a half of tests
  options.protocol.card_cap = 64;
  const auto records = runTests(options, 1, 6000, 0).value();
  const auto summarised = runAndSummariseTests(options, 1, 6000, 0, 2).value();
  ASSERT_EQ(summarised.tests.size(), 2u);
  EXPECT_EQ(summarised.tests[1].seed, records[1].seed);
  const WcstSummary expected = summarise(records);
  EXPECT_EQ(summarised.summary.tests, 6000u);
  for (const SummaryMeasure& m : summaryMeasures()) {
    EXPECT_EQ(summarised.summary.*(m.field), expected.*(m.field)) << m.name;
  }
  EXPECT_EQ(summarised.summary.completed_fraction, expected.completed_fraction);
  EXPECT_EQ(runAndSummariseTests(options, 1, 10, 0, 0).value().tests.size(), 0u);
}

}  // namespace
}  // namespace hybridcat::eval::wcst
