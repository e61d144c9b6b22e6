#include "hybridcat/eval/wcst/card_test_json.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hybridcat::eval::wcst {
namespace {

TEST(CardTestJson, ScoresByNameAndACsvLinePerTest) {
  TestOptions options;
  options.keep_trials = false;
  const auto tests = runTests(options, 1, 3, 1).value();
  ASSERT_EQ(tests.size(), 3u);
  const auto json = testToJson(tests[0]);
  EXPECT_EQ(json["seed"], tests[0].seed);
  EXPECT_EQ(json["cards"], tests[0].score.cards);
  EXPECT_EQ(json["perseverative_errors"], tests[0].score.perseverative_errors);

  std::ostringstream out;
  writeTestsCsv(tests, out);
  std::istringstream lines(out.str());
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("seed,cards,categories_completed,", 0), 0u) << header;
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(line.rfind(std::to_string(tests[rows - 1].seed) + ",", 0), 0u);
  }
  EXPECT_EQ(rows, 3u);
  std::ostringstream none;
  writeTestsCsv({}, none);
  EXPECT_TRUE(none.str().empty());
}

TEST(CardTestJson, TheSummaryHasEveryMeasure) {
  TestOptions options;
  options.keep_trials = false;
  const auto summary = summarise(runTests(options, 1, 2, 1).value());
  const auto json = summaryToJson(summary, true);
  for (const SummaryMeasure& m : summaryMeasures()) EXPECT_TRUE(json.contains(m.name)) << m.name;
  EXPECT_TRUE(json.contains("rule_weight_highest_fraction"));
  EXPECT_FALSE(summaryToJson(summary, false).contains("rule_weight_highest_fraction"));
}

TEST(CardTestJson, TheDocumentNamesTheSetupAndListsTheTestsWhenAsked) {
  TestOptions options;
  options.keep_trials = false;
  options.key_cards = KeyCards::Hidden;
  const auto tests = runTests(options, 1, 2, 1).value();
  const auto document = cardTestDocument(options, "paper", tests, true);
  EXPECT_EQ(document.at("protocol"), "paper");
  EXPECT_EQ(document.at("agent"), "learner");
  EXPECT_EQ(document.at("key_cards"), "hidden");
  EXPECT_EQ(document.at("card_cap"), options.protocol.card_cap);
  EXPECT_EQ(document.at("summary"), summaryToJson(summarise(tests), true));
  ASSERT_EQ(document.at("tests").size(), 2u);
  EXPECT_EQ(document["tests"][1], testToJson(tests[1]));
  EXPECT_FALSE(cardTestDocument(options, "paper", tests, false).contains("tests"));

  options.agent = AgentKind::Random;
  const auto random = cardTestDocument(options, "paper", runTests(options, 1, 2, 1).value(), false);
  EXPECT_EQ(random.at("agent"), "random");
  EXPECT_FALSE(random.contains("learner"));
  EXPECT_FALSE(random.contains("key_cards"));
}

}  // namespace
}  // namespace hybridcat::eval::wcst
