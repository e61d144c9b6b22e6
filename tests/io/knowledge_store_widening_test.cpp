// KnowledgeStore::widenSchema(): a store carried over to a schema with a color added.

#include <gtest/gtest.h>

#include <filesystem>

#include "hybridcat/core/rng.h"
#include "hybridcat/io/knowledge_store.h"
#include "scratch_files.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return testing::scratchDirectory("hybridcat_widening_test_", name);
}

std::string contents(const fs::path& path) { return testing::fileContents(path); }

Schema withOrange() {
  return Schema::create({{"color", {"red", "green", "yellow", "brown", "orange"}},
                         {"shape", {"circular", "rectangular"}}})
      .value();
}

// Uncertain percentages, so that the similarities the widening must keep are not all 0 or 1.
std::vector<double> uncertainObject(Rng& rng, std::size_t colors) {
  std::vector<double> v(colors + 2, 0.0);
  const std::size_t color = rng.uniformIndex(4);
  const double main = 0.6 + 0.4 * rng.uniform01();
  for (std::size_t c = 0; c < 4; ++c) v[c] = c == color ? main : (1.0 - main) / 3.0;
  const double round = rng.uniformIndex(2) == 0 ? 0.9 : 0.1;
  v[colors] = round;
  v[colors + 1] = 1.0 - round;
  return v;
}

// One learning step on `values`, rewarded as "rectangular to box 2, circular to box 1".
void step(Learner& learner, KnowledgeStore& store, std::vector<double> values) {
  Episode episode;
  episode.source = "test";
  episode.features = std::move(values);
  const Decision d = learner.perceive(episode.features).value();
  episode.decision = d;
  episode.performed = d.action;
  const ActionId correct = episode.features.back() > 0.5 ? 1u : 0u;
  episode.reward = d.action == correct ? 1.0 : -1.0;
  ASSERT_TRUE(learner.reward(d, episode.reward).ok());
  episode.events.assign(learner.lastEvents().begin(), learner.lastEvents().end());
  ASSERT_TRUE(store.recordStep(learner, episode).ok());
}

TEST(KnowledgeStoreWidening, ANamedColorJoinsEveryCategoryAndEpisodeAndReplayStaysExact) {
  const fs::path file = scratch("named") / "kb.sqlite";
  auto learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                 LearnerOptions::defaults(), 5)
                     .value();
  Rng rng(17);
  {
    auto store = KnowledgeStore::create(file.string(), learner.state()).value();
    for (int i = 0; i < 60; ++i) step(learner, store, uncertainObject(rng, 4));
    const LearnerState before = store.currentState();
    ASSERT_GT(before.categories.size(), 1u);
    ASSERT_TRUE(store.widenSchema(withOrange()).ok());
    EXPECT_EQ(store.currentState(), widenState(before, withOrange()).value());
  }
  auto store = KnowledgeStore::open(file.string()).value();
  EXPECT_EQ(store.initialState().schema, withOrange());
  const LearnerState state = store.currentState();
  for (const Category& c : state.categories) {
    for (const IntervalVector& v : c.features[0]) {
      ASSERT_EQ(v.bounds.size(), 5u);
      EXPECT_EQ(v.bounds[4], (Interval{0.0, 0.0}));
    }
  }
  const auto episodes = store.episodes().value();
  ASSERT_EQ(episodes.size(), 60u);
  for (const Episode& e : episodes) {
    ASSERT_EQ(e.features.size(), 7u);
    EXPECT_EQ(e.features[4], 0.0);
  }
  // The widened log replays to the stored state, decision for decision.
  auto replayed = Learner::fromState(store.initialState()).value();
  const auto decisions = replayEpisodes(replayed, episodes).value();
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_EQ(decisions[i], episodes[i].decision) << "episode " << episodes[i].id;
  }
  EXPECT_EQ(replayed.state(), state);
  // The learner goes on in the wide schema, and an orange object is a kind of its own.
  auto wide = store.learner().value();
  std::vector<double> orange{0.0, 0.0, 0.0, 0.0, 1.0, 0.9, 0.1};
  const Decision d = wide.perceive(orange).value();
  EXPECT_TRUE(d.new_category);
}

TEST(KnowledgeStoreWidening, ASchemaThatDoesNotWidenTheStoreIsRefusedAndTheFileKept) {
  const fs::path file = scratch("refused") / "kb.sqlite";
  auto learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                 LearnerOptions::defaults(), 5)
                     .value();
  Rng rng(3);
  auto store = KnowledgeStore::create(file.string(), learner.state()).value();
  for (int i = 0; i < 10; ++i) step(learner, store, uncertainObject(rng, 4));
  const std::string before = contents(file);
  const Schema reordered = Schema::create({{"color", {"green", "red", "yellow", "brown"}},
                                           {"shape", {"circular", "rectangular"}}})
                               .value();
  const Schema narrower = Schema::create({{"color", {"red", "green", "yellow"}},
                                          {"shape", {"circular", "rectangular"}}})
                              .value();
  const Schema renamed = Schema::create({{"colour", {"red", "green", "yellow", "brown"}},
                                         {"shape", {"circular", "rectangular"}}})
                             .value();
  for (const Schema& other : {reordered, narrower, renamed}) {
    const Status refused = store.widenSchema(other);
    ASSERT_FALSE(refused.ok()) << other.describe();
    EXPECT_EQ(refused.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(refused.error().message.find(other.describe()), std::string::npos)
        << refused.error().message;
    EXPECT_NE(refused.error().message.find("does not widen"), std::string::npos);
  }
  EXPECT_EQ(store.initialState().schema, Schema::sortingScenario());
  EXPECT_EQ(contents(file), before);
  // The same schema is nothing to do.
  EXPECT_TRUE(store.widenSchema(Schema::sortingScenario()).ok());
  EXPECT_EQ(contents(file), before);
}

TEST(SchemaWidening, PositionsNameWhereEachValueGoes) {
  const Schema wide =
      Schema::create({{"color", {"red", "green", "orange", "yellow", "brown", "unknown"}},
                      {"shape", {"circular", "rectangular"}}})
          .value();
  const auto positions = Schema::sortingScenario().positionsIn(wide).value();
  EXPECT_EQ(positions, (std::vector<std::size_t>{0, 1, 3, 4, 6, 7}));
  const std::vector<double> values{0.1, 0.2, 0.3, 0.4, 0.8, 0.2};
  EXPECT_EQ(widenValues(values, positions, wide.valueCount()),
            (std::vector<double>{0.1, 0.2, 0.0, 0.3, 0.4, 0.0, 0.8, 0.2}));
}

}  // namespace
}  // namespace hybridcat::io
