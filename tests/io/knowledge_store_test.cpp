#include "hybridcat/io/knowledge_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hybridcat/core/rng.h"
#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hybridcat_store_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

Learner freshLearner() {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                         LearnerOptions::defaults(), 21)
      .value();
}

std::vector<double> object(Rng& rng) {
  std::vector<double> v(6, 0.0);
  v[rng.uniformIndex(4)] = 1.0;
  v[4 + rng.uniformIndex(2)] = 1.0;
  return v;
}

// Runs `steps` learning steps and records each in the store.
void learnAndStore(Learner& learner, KnowledgeStore& store, Rng& rng, int steps) {
  for (int i = 0; i < steps; ++i) {
    Episode episode;
    episode.source = "test";
    episode.features = object(rng);
    const Decision d = learner.perceive(episode.features).value();
    episode.decision = d;
    episode.performed = d.action;
    episode.reward =
        d.action == (episode.features[4] > 0 ? 1u : 0u) ? Reward::Positive : Reward::Negative;
    ASSERT_TRUE(learner.reward(d, episode.reward).ok());
    episode.events.assign(learner.lastEvents().begin(), learner.lastEvents().end());
    ASSERT_TRUE(store.recordStep(learner, episode).ok());
  }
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

TEST(KnowledgeJson, OptionsAFileDoesNotNameKeepTheirReferenceValues) {
  auto json = knowledgeToJson(freshLearner().state());
  json["options"].erase("feature_similarity");
  json["options"].erase("merge_evidence");
  auto back = knowledgeFromJson(json);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->options.feature_similarity, FeatureSimilarity::Paper);
  EXPECT_EQ(back->options.merge_evidence, MergeEvidence::Similarity);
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

TEST(KnowledgeStore, RoundTripAfterALongRunContinuesIdentically) {
  const auto dir = scratch("roundtrip");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state());
    ASSERT_TRUE(store.ok()) << store.error().message;
    Rng rng(9);
    learnAndStore(learner, *store, rng, 150);
  }
  auto reopened = KnowledgeStore::open(path);
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  EXPECT_EQ(reopened->episodeCount(), 150);
  Learner restored = reopened->learner().value();
  EXPECT_EQ(restored.state(), learner.state());
  EXPECT_EQ(restored.similarityMatrix(), learner.similarityMatrix());
  Rng a(77), b(77);
  for (int i = 0; i < 50; ++i) {
    const auto oa = object(a), ob = object(b);
    const Decision da = learner.perceive(oa).value();
    const Decision db = restored.perceive(ob).value();
    ASSERT_EQ(da, db);
    ASSERT_TRUE(learner.reward(da, Reward::Negative).ok());
    ASSERT_TRUE(restored.reward(db, Reward::Negative).ok());
  }
  // The log replays into the same knowledge.
  Learner replayed = Learner::fromState(reopened->initialState()).value();
  ASSERT_TRUE(replayEpisodes(replayed, reopened->episodes().value()).ok());
  EXPECT_EQ(replayed.state(), reopened->currentState());
}

TEST(KnowledgeStore, UndoRestoresThePreviousState) {
  const auto dir = scratch("undo");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  auto store = KnowledgeStore::create(path, learner.state()).value();
  Rng rng(2);
  learnAndStore(learner, store, rng, 20);
  const LearnerState before_last = store.currentState();
  learnAndStore(learner, store, rng, 1);
  auto undone = store.undoLast();
  ASSERT_TRUE(undone.ok()) << undone.error().message;
  EXPECT_EQ(undone->state(), before_last);
  EXPECT_EQ(store.episodeCount(), 20);
  EXPECT_EQ(KnowledgeStore::open(path)->currentState(), before_last);
}

TEST(KnowledgeStore, UndoAndReplayStartFromAnImport) {
  const auto dir = scratch("import");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  auto store = KnowledgeStore::create(path, learner.state()).value();
  Rng rng(6);
  learnAndStore(learner, store, rng, 10);
  // Import other knowledge, learn two more steps from it, undo one.
  Learner other = freshLearner();
  Rng other_rng(60);
  for (int i = 0; i < 25; ++i) {
    const Decision d = other.perceive(object(other_rng)).value();
    ASSERT_TRUE(other.reward(d, Reward::Negative).ok());
  }
  ASSERT_TRUE(store.replaceState(other.state()).ok());
  EXPECT_EQ(store.baseEpisode(), 10);
  learnAndStore(other, store, rng, 1);
  const LearnerState after_first = store.currentState();
  learnAndStore(other, store, rng, 1);
  auto reopened = KnowledgeStore::open(path).value();
  EXPECT_EQ(reopened.baseState(), store.baseState());
  EXPECT_EQ(reopened.undoLast()->state(), after_first);
  EXPECT_TRUE(reopened.undoLast().ok());
  auto refused = reopened.undoLast();
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("since the import"), std::string::npos);
  EXPECT_EQ(reopened.currentState(), reopened.baseState());  // back at the imported knowledge
}

TEST(KnowledgeStore, RefusesToOverwriteAnExistingFile) {
  const auto dir = scratch("exists");
  const std::string path = (dir / "kb.db").string();
  std::ofstream(path) << "precious";
  EXPECT_FALSE(KnowledgeStore::create(path, freshLearner().state()).ok());
  EXPECT_EQ(contents(path), "precious");
}

TEST(KnowledgeStore, DamagedTruncatedAndForeignFilesAreRefusedUntouched) {
  const auto dir = scratch("damaged");
  const std::string good = (dir / "good.db").string();
  {
    Learner learner = freshLearner();
    auto store = KnowledgeStore::create(good, learner.state()).value();
    Rng rng(1);
    learnAndStore(learner, store, rng, 30);
  }
  ASSERT_TRUE(KnowledgeStore::open(good).ok());
  // Checkpoint so that the main file holds everything, then make damaged copies.
  fs::remove(good + "-wal");
  fs::remove(good + "-shm");
  const std::string bytes = contents(good);

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.db", bytes.substr(0, bytes.size() / 2)},
      {"garbage.db", std::string(4096, 'x')},
      {"empty.db", ""},
      {"flipped.db",
       [&] {
         std::string b = bytes;
         for (std::size_t i = 4096; i < b.size(); i += 97) b[i] = static_cast<char>(~b[i]);
         return b;
       }()},
  };
  for (const auto& [name, data] : cases) {
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << data;
    auto store = KnowledgeStore::open(path.string());
    EXPECT_FALSE(store.ok()) << name;
    if (!store.ok()) {
      EXPECT_NE(store.error().message.find(path.string()), std::string::npos);
    }
    EXPECT_EQ(contents(path), data) << name << " was modified";
  }
}

}  // namespace
}  // namespace hybridcat::io
