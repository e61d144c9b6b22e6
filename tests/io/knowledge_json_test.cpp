#include "hybridcat/io/knowledge_json.h"

#include <gtest/gtest.h>

#include "hybridcat/core/rng.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;

Learner freshLearner(LearnerOptions options = LearnerOptions::defaults()) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 21)
      .value();
}

TEST(KnowledgeJson, ExportImportRoundTripIsExact) {
  Learner learner = freshLearner();
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    std::vector<double> v(6);
    for (double& x : v) x = rng.uniform01();
    const Decision d = learner.perceive(v).value();
    ASSERT_TRUE(learner.reward(d, static_cast<Reward>(rng.uniformIndex(3))).ok());
  }
  const LearnerState state = learner.state();
  const std::string text = knowledgeToJson(state).dump(2);
  auto back = parseKnowledge(text, "export.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  EXPECT_EQ(knowledgeToJson(*back).dump(2), text);
}

TEST(KnowledgeJson, ContradictionCountsAreWrittenOnlyWhenSet) {
  LearnerState state = freshLearner().state();
  Category category =
      Category::fromObject(1, state.schema, state.actions.size(), std::vector<double>(6, 0.5));
  category.experiences[1] = Experience::Positive;
  state.categories.push_back(category);
  state.next_id = 2;
  const auto plain = knowledgeToJson(state);
  EXPECT_FALSE(plain.at("categories").at(0).contains("contradictions"));
  state.categories[0].contradictions[1] = 2;
  const auto counted = knowledgeToJson(state);
  EXPECT_EQ(counted.at("categories").at(0).at("contradictions").at("fruit-basket"), 2);
  auto back = knowledgeFromJson(counted);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  auto zero = knowledgeFromJson(plain);
  ASSERT_TRUE(zero.ok());
  EXPECT_EQ(zero->categories[0].contradictions, (std::vector<std::uint32_t>{0, 0, 0}));
  auto wrong = counted;
  wrong["categories"][0]["contradictions"] = {{"oven", 1}};
  const auto refused = knowledgeFromJson(wrong);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("oven"), std::string::npos);
}

// lapses = doubt (D51): the confirmations, a pending doubt and the kind it waits on (D64), the
// joints' agreements, the learner's counts of rewards and lapses and the category last
// surprised (D61) go through a file, and damaged ones are refused.
TEST(KnowledgeJson, LapseCountsAndDoubtsRoundTrip) {
  // The doubt below is heard by the change detector at once (D62 would withhold it).
  LearnerOptions options = LearnerOptions::defaults();
  options.doubted_surprise = DoubtedSurprise::Counts;
  Learner learner = freshLearner(options);
  const std::vector<double> red_apple{1, 0, 0, 0, 1, 0};
  for (const Reward reward : {Reward::Positive, Reward::Positive, Reward::Positive,
                              Reward::Negative, Reward::Positive, Reward::Negative}) {
    Decision d = learner.perceive(red_apple).value();
    d.action = 1;
    ASSERT_TRUE(learner.reward(d, reward).ok());
  }
  const LearnerState state = learner.state();
  ASSERT_EQ(state.lapses_seen, 1u);
  ASSERT_EQ(state.categories.front().doubted[1], 1u);
  const nlohmann::json j = knowledgeToJson(state);
  const nlohmann::json& category = j.at("categories").at(0);
  EXPECT_EQ(category.at("confirmations").at("fruit-basket"), 4);
  EXPECT_EQ(category.at("doubted").at("fruit-basket"), 1);
  EXPECT_EQ(category.at("joints").at(0).at("agreed"), (std::vector<int>{0, 3, 0}));
  // The second doubt came after a lapse was seen: it is the red apples' own (D64).
  EXPECT_EQ(category.at("joints").at(0).at("doubted"), (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(j.at("rewards_heard"), 6);
  EXPECT_EQ(j.at("lapses_seen"), 1);
  // The doubt after the lapse surprised the detector (repeated_surprise = once).
  ASSERT_EQ(state.last_surprised, state.categories.front().id);
  EXPECT_EQ(j.at("last_surprised"), state.last_surprised);
  auto back = knowledgeFromJson(j);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  EXPECT_TRUE(Learner::fromState(*back).ok());
  // A believing learner's file has none of them.
  const nlohmann::json plain =
      knowledgeToJson(Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                      LearnerOptions::reference(), 1)
                          .value()
                          .state());
  EXPECT_FALSE(plain.contains("rewards_heard"));
  EXPECT_FALSE(plain.contains("last_surprised"));
  auto negative = j;
  negative["lapses_seen"] = -1;
  const auto refused = knowledgeFromJson(negative);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("lapses_seen"), std::string::npos);
  auto twice = j;
  twice["categories"][0]["doubted"]["fruit-basket"] = 2;
  auto damaged = knowledgeFromJson(twice);
  ASSERT_TRUE(damaged.ok());  // a sound file; the learner refuses the knowledge in it
  const auto not_restored = Learner::fromState(*damaged);
  ASSERT_FALSE(not_restored.ok());
  EXPECT_NE(not_restored.error().message.find("doubt"), std::string::npos);
  // A kind that waits on a doubt its category does not hold.
  auto kind_only = j;
  kind_only["categories"][0].erase("doubted");
  auto orphan = knowledgeFromJson(kind_only);
  ASSERT_TRUE(orphan.ok()) << orphan.error().message;
  const auto orphan_restored = Learner::fromState(*orphan);
  ASSERT_FALSE(orphan_restored.ok());
  EXPECT_NE(orphan_restored.error().message.find("joint that doubts"), std::string::npos)
      << orphan_restored.error().message;
}

// failed_retry = record (D65): that a kind had been rewarded for an experience a failure
// overturned goes through a file, and a mark beside no failure is refused.
TEST(KnowledgeJson, OverturnedCountsRoundTrip) {
  Learner learner = freshLearner();
  const std::vector<double> red_apple{1, 0, 0, 0, 1, 0};
  for (const Reward reward : {Reward::Positive, Reward::Negative}) {
    Decision d = learner.perceive(red_apple).value();
    d.action = 1;
    ASSERT_TRUE(learner.reward(d, reward).ok());
  }
  const LearnerState state = learner.state();
  const nlohmann::json j = knowledgeToJson(state);
  EXPECT_EQ(j.at("categories").at(0).at("joints").at(0).at("overturned"),
            (std::vector<int>{0, 1, 0}));
  auto back = knowledgeFromJson(j);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  auto positive = j;
  positive["categories"][0]["experiences"]["fruit-basket"] = "positive";
  positive["categories"][0].erase("estimates");  // its mean is the failure's
  auto read = knowledgeFromJson(positive);
  ASSERT_TRUE(read.ok()) << read.error().message;
  const auto refused = Learner::fromState(*read);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("overturned"), std::string::npos)
      << refused.error().message;
}

// reward_values = estimate (D53): the mean rewards and their counts go through a file; the
// sign reading writes none, and a bad estimate is refused.
TEST(KnowledgeJson, RewardEstimatesRoundTrip) {
  Learner learner = freshLearner();
  const std::vector<double> red_apple{1, 0, 0, 0, 1, 0};
  for (const double reward : {0.5, 0.75}) {
    Decision d = learner.perceive(red_apple).value();
    d.action = 0;
    ASSERT_TRUE(learner.reward(d, reward).ok());
  }
  const LearnerState state = learner.state();
  nlohmann::json j = knowledgeToJson(state);
  const nlohmann::json& estimate = j.at("categories").at(0).at("estimates").at("toy-box");
  EXPECT_EQ(estimate.at("mean"), 0.625);
  EXPECT_EQ(estimate.at("rewards"), 2);
  auto back = knowledgeFromJson(j);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  EXPECT_TRUE(Learner::fromState(*back).ok());
  j["categories"][0]["estimates"]["toy-box"]["mean"] = "high";
  EXPECT_FALSE(knowledgeFromJson(j).ok());
  j["categories"][0]["estimates"]["toy-box"]["mean"] = -0.5;  // of the other sign
  EXPECT_FALSE(Learner::fromState(knowledgeFromJson(j).value()).ok());
  // The sign reading's file has none, though it heard the same rewards.
  Learner signs = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                  LearnerOptions::reference(), 1)
                      .value();
  Decision d = signs.perceive(red_apple).value();
  ASSERT_TRUE(signs.reward(d, 0.5).ok());
  const nlohmann::json plain = knowledgeToJson(signs.state());
  EXPECT_EQ(plain.at("categories").size(), 1u);
  EXPECT_EQ(plain.dump().find("estimates"), std::string::npos);
}

TEST(KnowledgeJson, ChangeEvidenceHypothesisScoresAndWorldChangesAreWrittenOnlyWhenSet) {
  LearnerState state = freshLearner().state();
  const auto plain = knowledgeToJson(state);
  EXPECT_FALSE(plain.contains("change_evidence"));
  EXPECT_FALSE(plain.contains("hypothesis_scores"));
  EXPECT_FALSE(plain.contains("world_changes"));
  EXPECT_FALSE(plain.contains("volatility_evidence"));
  state.change_evidence = 1.25;
  state.hypothesis_scores = {-3.5, -1.0, -0.25};
  state.world_changes = 3;
  state.volatility_evidence = -0.75;
  const auto scored = knowledgeToJson(state);
  EXPECT_EQ(scored.at("change_evidence"), 1.25);
  EXPECT_EQ(scored.at("world_changes"), 3);
  EXPECT_EQ(scored.at("volatility_evidence"), -0.75);
  EXPECT_EQ(scored.at("hypothesis_scores").size(), 3u);
  auto back = knowledgeFromJson(scored);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, state);
  auto zero = knowledgeFromJson(plain);
  ASSERT_TRUE(zero.ok());
  EXPECT_EQ(zero->change_evidence, 0.0);
  EXPECT_TRUE(zero->hypothesis_scores.empty());
  EXPECT_EQ(zero->world_changes, 0u);
  EXPECT_EQ(zero->volatility_evidence, 0.0);
  auto negative = scored;
  negative["world_changes"] = -2;
  const auto refused = knowledgeFromJson(negative);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("world_changes"), std::string::npos)
      << refused.error().message;
  for (const char* evidence : {"change_evidence", "volatility_evidence"}) {
    auto text = scored;
    text[evidence] = "high";
    const auto named = knowledgeFromJson(text);
    ASSERT_FALSE(named.ok()) << evidence;
    EXPECT_NE(named.error().message.find(std::string(evidence) + " is \"high\", not a number"),
              std::string::npos)
        << named.error().message;
  }
}

TEST(KnowledgeJson, OptionsAFileDoesNotNameKeepTheirReferenceValues) {
  auto json = knowledgeToJson(freshLearner().state());
  json["options"].erase("feature_similarity");
  json["options"].erase("merge_evidence");
  json["options"].erase("change_attention");  // as in every file written before it existed
  json["options"].erase("change_alternative");
  json["options"].erase("untried_ties");
  json["options"].erase("witness_prior");
  json["options"].erase("volatile_hazard");
  auto back = knowledgeFromJson(json);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->options.feature_similarity, FeatureSimilarity::Paper);
  EXPECT_EQ(back->options.merge_evidence, MergeEvidence::Similarity);
  EXPECT_EQ(back->options.change_attention, ChangeAttention::Weights);
  EXPECT_EQ(back->options.change_alternative, ChangeAlternative::EvenOdds);
  EXPECT_EQ(back->options.untried_ties, UntriedTies::Uniform);
  EXPECT_EQ(back->options.witness_prior, WitnessPrior::Even);
  EXPECT_EQ(back->options.volatile_hazard, 0.0);
}

TEST(KnowledgeJson, OptionsAreNumbersAndNamesAndVersionOneStringsStillRead) {
  const auto state = freshLearner().state();
  auto json = knowledgeToJson(state);
  EXPECT_TRUE(json["options"]["theta_mc"].is_number());
  EXPECT_TRUE(json["options"]["fit_tie"].is_string());
  // Version 1 wrote every option as text.
  json["version"] = 1;
  for (auto& [name, value] : json["options"].items()) {
    if (value.is_number()) value = value.dump();
  }
  auto back = knowledgeFromJson(json);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->options, state.options);

  json["options"]["theta_mc"] = true;
  const auto wrong_type = knowledgeFromJson(json);
  ASSERT_FALSE(wrong_type.ok());
  EXPECT_NE(wrong_type.error().message.find("theta_mc"), std::string::npos);
  json["options"]["theta_mc"] = 7.5;
  const auto out_of_range = knowledgeFromJson(json);
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.error().message.find("theta_mc"), std::string::npos);
}

TEST(KnowledgeJson, RefusesNewerVersionsAndOtherFormats) {
  auto json = knowledgeToJson(freshLearner().state());
  json["version"] = kKnowledgeVersion + 1;
  auto newer = knowledgeFromJson(json);
  ASSERT_FALSE(newer.ok());
  EXPECT_EQ(newer.error().code, ErrorCode::Unsupported);
  EXPECT_NE(newer.error().message.find("newer"), std::string::npos);
  json["format"] = "something-else";
  EXPECT_FALSE(knowledgeFromJson(json).ok());
  EXPECT_FALSE(parseKnowledge("{ not json", "x.json").ok());
}

TEST(KnowledgeJson, ANumberTooLargeForADoubleIsAParseError) {
  // Found by fuzz/fuzz_knowledge_json: nlohmann reports it as out_of_range, not parse_error.
  auto read = parseKnowledge(R"({"format": "hybridcat-knowledge", "step": 4.5e8855})", "big.json");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().code, ErrorCode::ParseError);
  EXPECT_NE(read.error().message.find("big.json: not valid JSON"), std::string::npos)
      << read.error().message;
}

TEST(KnowledgeJson, AWholeNumberFieldRefusesAFloatOrANumberBeyondItsType) {
  // Found by fuzz/fuzz_knowledge_json in a ten-million-execution run: a "version" of
  // 22222222222222222222222222222222 is read as a float, and converting it to an int was
  // undefined behaviour (fuzz/corpus/knowledge_json/version-beyond-int.json).
  auto json = knowledgeToJson(freshLearner().state());
  json["version"] = 2.2222222222222222e31;
  auto read = knowledgeFromJson(json);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().code, ErrorCode::ParseError);
  EXPECT_NE(read.error().message.find("version: 2.222222222222222"), std::string::npos)
      << read.error().message;
  EXPECT_NE(read.error().message.find("is not a whole number from -2147483648 to 2147483647"),
            std::string::npos);
  json = knowledgeToJson(freshLearner().state());
  json["version"] = 4294967296;  // a whole number, beyond an int
  EXPECT_FALSE(knowledgeFromJson(json).ok());
  json = knowledgeToJson(freshLearner().state());
  json["step"] = 1.5;
  EXPECT_FALSE(knowledgeFromJson(json).ok());
  EXPECT_TRUE(knowledgeFromJson(knowledgeToJson(freshLearner().state())).ok());
}

TEST(KnowledgeJson, RefusesANegativeStepOrNextIdInsteadOfWrappingIt) {
  for (const char* count : {"step", "next_id"}) {
    auto json = knowledgeToJson(freshLearner().state());
    json[count] = -5;
    auto read = knowledgeFromJson(json);
    ASSERT_FALSE(read.ok()) << count;
    EXPECT_NE(read.error().message.find(std::string(count) + " is -5, not a whole number >= 0"),
              std::string::npos)
        << read.error().message;
  }
}

TEST(KnowledgeJson, TheShowDocumentAddsWeightsByNameAndTheSimilarities) {
  Learner learner = freshLearner();
  for (const std::vector<double>& object :
       {std::vector<double>{1, 0, 0, 0, 1, 0}, std::vector<double>{0, 0, 1, 0, 0, 1}}) {
    const Decision d = learner.perceive(object).value();
    ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
  }
  const auto document = knowledgeDocument(learner, 2);
  EXPECT_EQ(document["episodes"], 2);
  EXPECT_EQ(document["weights"]["color"], learner.weights()[0]);
  EXPECT_EQ(document["weights"]["experience"], learner.weights()[2]);
  ASSERT_EQ(document["category_ids"].size(), learner.categoryCount());
  ASSERT_EQ(document["similarities"].size(), learner.categoryCount());
  const auto ids = learner.categoryIds();
  EXPECT_EQ(document["similarities"][0][1].get<double>(), learner.similarity(ids[0], ids[1]));
  EXPECT_EQ(document["categories"].size(), learner.categoryCount());
}

TEST(KnowledgeJson, EveryParameterWithItsValueInEveryPreset) {
  const auto parameters = parametersToJson();
  ASSERT_EQ(parameters.size(), learnerParameters().size());
  for (const auto& entry : parameters) {
    for (const auto& preset : LearnerOptions::presetNames()) {
      ASSERT_TRUE(entry.contains(preset)) << entry["name"];
    }
  }
  EXPECT_EQ(parameters[0]["name"], learnerParameters()[0].name);
  EXPECT_TRUE(parameters[0]["reference"].is_number());
}

TEST(KnowledgeJson, TheHistoryDocumentNamesWhatMadeItAndListsEveryEpisodeInOrder) {
  const ActionSet actions = ActionSet::sortingScenario();
  std::vector<Episode> episodes(2);
  episodes[0].id = 1;
  episodes[0].source = "stream:1";
  episodes[0].performed = 2;
  episodes[0].reward = -1.0;
  episodes[1].id = 2;
  episodes[1].source = "stream:2";
  const auto document = historyDocument(episodes, actions);
  EXPECT_EQ(document.at("provenance").at("format"), kHistoryFormat);
  EXPECT_EQ(document.at("provenance").at("format_version"), kHistoryVersion);
  ASSERT_EQ(document.at("episodes").size(), 2u);
  EXPECT_EQ(document["episodes"][0], episodeToJson(episodes[0], actions));
  EXPECT_EQ(document["episodes"][1]["source"], "stream:2");
  EXPECT_TRUE(historyDocument({}, actions).at("episodes").empty());
}

}  // namespace
}  // namespace hybridcat::io
