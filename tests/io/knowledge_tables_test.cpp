// The store's knowledge as tables: what plain SQL sees, an exact round trip, and the migration
// of version 1 stores, which held the knowledge as one JSON text, and of version 2 stores,
// which did not count the world changes.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "hybridcat/core/rng.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/knowledge_store.h"
#include "scratch_files.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return testing::scratchDirectory("hybridcat_tables_test_", name);
}

// Runs `steps` steps of a sorting-like task on the learner, the share `slips` of the rewards
// flipped.
void learn(Learner& learner,
           int steps,
           std::uint64_t seed,
           KnowledgeStore* store = nullptr,
           double slips = 0.0) {
  Rng rng(seed);
  for (int i = 0; i < steps; ++i) {
    std::vector<double> values(6, 0.0);
    values[rng.uniformIndex(4)] = 0.7 + 0.3 * rng.uniform01();
    values[4 + rng.uniformIndex(2)] = 1.0;
    const Decision d = learner.perceive(values).value();
    const bool right = (d.action == (values[4] > 0 ? 1u : 0u)) != rng.bernoulli(slips);
    const Reward reward = right ? Reward::Positive : Reward::Negative;
    ASSERT_TRUE(learner.reward(d, reward).ok());
    if (store) {
      Episode episode;
      episode.source = "test";
      episode.features = values;
      episode.decision = d;
      episode.performed = d.action;
      episode.reward = valueOf(reward);
      ASSERT_TRUE(store->recordStep(learner, episode).ok());
    }
  }
}

// Runs a query that gives one number.
double scalar(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK) << sql;
  double value = -1;
  if (sqlite3_step(statement) == SQLITE_ROW) value = sqlite3_column_double(statement, 0);
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return value;
}

Learner freshLearner(LearnerOptions options = LearnerOptions::defaults()) {
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 5)
      .value();
}

TEST(KnowledgeTables, PlainSqlSeesTheCategoriesTheirIntervalsExperiencesAndWeights) {
  const fs::path dir = scratch("sql");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  auto store = KnowledgeStore::create(path, learner.state()).value();
  learn(learner, 40, 3, &store);

  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM categories"),
            static_cast<double>(learner.categoryCount()));
  const CategoryId first = learner.categoryIds().front();
  const Category& category = *learner.findCategory(first);
  EXPECT_EQ(scalar(path, "SELECT objects FROM categories WHERE id = " + std::to_string(first)),
            static_cast<double>(category.objects));
  const Interval red = category.features[0][0].bounds[0];
  const std::string where = " FROM intervals WHERE category = " + std::to_string(first) +
                            " AND feature = 'color' AND vector = 0 AND characteristic = 'red'";
  EXPECT_EQ(scalar(path, "SELECT lower" + where), red.lower);
  EXPECT_EQ(scalar(path, "SELECT upper" + where), red.upper);
  EXPECT_EQ(scalar(path, "SELECT value FROM weights WHERE attribute = 'experience'"),
            learner.weights().back());
  std::size_t experiences = 0;
  for (CategoryId id : learner.categoryIds()) {
    for (Experience e : learner.findCategory(id)->experiences) experiences += e != Experience::None;
  }
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM experiences WHERE experience != 'none'"),
            static_cast<double>(experiences));
  EXPECT_EQ(scalar(path, "SELECT step FROM learner"), static_cast<double>(learner.step()));
  EXPECT_EQ(scalar(path, "SELECT value FROM options WHERE name = 'theta_mc'"),
            learner.options().theta_mc);
  fs::remove_all(dir);
}

TEST(KnowledgeTables, AReopenedStoreHoldsExactlyTheLearnersState) {
  const fs::path dir = scratch("exact");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 120, 11, &store);
    EXPECT_EQ(store.currentState(), learner.state());
  }
  auto reopened = KnowledgeStore::open(path).value();
  EXPECT_EQ(reopened.currentState(), learner.state());
  fs::remove_all(dir);
}

// A store as version 1 wrote it: the same meta and episodes, the knowledge as JSON.
void writeVersion1(const std::string& path, const LearnerState& initial, const LearnerState& now) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const std::string sql =
      "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE knowledge (id INTEGER PRIMARY KEY CHECK (id = 1), step INTEGER NOT NULL, "
      "state TEXT NOT NULL);"
      "CREATE TABLE episodes (id INTEGER PRIMARY KEY, time TEXT NOT NULL, source TEXT NOT NULL, "
      "features TEXT NOT NULL, decision TEXT NOT NULL, performed TEXT NOT NULL, reward TEXT NOT "
      "NULL, events TEXT NOT NULL, correct_action TEXT);";
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO meta (key, value) VALUES (?, ?)", -1, &insert, nullptr);
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"format", "hybridcat-store"},
                                   {"version", "1"},
                                   {"initial_state", knowledgeToJson(initial).dump()}}) {
    sqlite3_bind_text(insert, 1, key.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(insert, 2, value.c_str(), -1, SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_reset(insert);
  }
  sqlite3_finalize(insert);
  sqlite3_prepare_v2(db, "INSERT INTO knowledge (id, step, state) VALUES (1, ?, ?)", -1, &insert,
                     nullptr);
  sqlite3_bind_int64(insert, 1, static_cast<sqlite3_int64>(now.step));
  const std::string text = knowledgeToJson(now).dump();
  sqlite3_bind_text(insert, 2, text.c_str(), -1, SQLITE_TRANSIENT);
  ASSERT_EQ(sqlite3_step(insert), SQLITE_DONE);
  sqlite3_finalize(insert);
  sqlite3_close(db);
}

TEST(KnowledgeTables, AVersion1StoreIsMigratedOnOpen) {
  const fs::path dir = scratch("migrate");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  const LearnerState initial = learner.state();
  learn(learner, 60, 17);
  writeVersion1(path, initial, learner.state());

  {
    // A reader reads it as it is and leaves it so.
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), learner.state());
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 1);
  }
  {
    auto store = KnowledgeStore::open(path);
    ASSERT_TRUE(store.ok()) << store.error().message;
    EXPECT_EQ(store->currentState(), learner.state());
    EXPECT_EQ(store->initialState(), initial);
  }
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'knowledge'"), 0);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM categories"),
            static_cast<double>(learner.categoryCount()));
  // Opened again, as the present version, and it goes on learning.
  auto store = KnowledgeStore::open(path).value();
  EXPECT_EQ(store.currentState(), learner.state());
  learn(learner, 5, 18, &store);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly).value().currentState(),
            learner.state());
  fs::remove_all(dir);
}

// Drops what stores after `version` added, and sets the version, so that the file is as a
// store of that version held the knowledge.
void makeVersion(const std::string& path, int version) {
  std::string sql;
  if (version < 9) {
    // One task, without a task column; its states in meta.
    const std::pair<const char*, const char*> tables[] = {
        {"learner",
         "1 AS id, step, next_id, rng, hypothesis_scores, change_evidence, world_changes, "
         "volatility_evidence, rewards_heard, lapses_seen"},
        {"options", "name, value"},
        {"weights", "position, attribute, value"},
        {"categories", "id, objects, joints, first_seen, last_seen"},
        {"interval_vectors", "category, feature, vector, count"},
        {"intervals", "category, feature, vector, characteristic, lower, upper"},
        {"experiences",
         "category, action, experience, contradictions, confirmations, doubted, estimate, "
         "rewarded"}};
    for (const auto& [table, columns] : tables) {
      sql += std::string("CREATE TABLE old_") + table + " AS SELECT " + columns + " FROM " + table +
             "; DROP TABLE " + table + "; ALTER TABLE old_" + table + " RENAME TO " + table + ";";
    }
    sql +=
        "INSERT INTO meta (key, value) SELECT 'initial_state', initial_state FROM tasks;"
        "DROP TABLE tasks; DROP INDEX episodes_by_request;"
        "ALTER TABLE episodes DROP COLUMN task;"
        "CREATE UNIQUE INDEX episodes_by_request ON episodes (request_id);";
  }
  if (version == 9) sql += "ALTER TABLE learner DROP COLUMN last_surprised;";
  if (version < 8) {
    sql +=
        "ALTER TABLE experiences DROP COLUMN estimate;"
        "ALTER TABLE experiences DROP COLUMN rewarded;";
  }
  if (version < 7) {
    sql +=
        "ALTER TABLE categories DROP COLUMN first_seen;"
        "ALTER TABLE categories DROP COLUMN last_seen;";
  }
  if (version < 6) {
    sql +=
        "ALTER TABLE learner DROP COLUMN rewards_heard;"
        "ALTER TABLE learner DROP COLUMN lapses_seen;"
        "ALTER TABLE experiences DROP COLUMN confirmations;"
        "ALTER TABLE experiences DROP COLUMN doubted;";
  }
  if (version < 5) sql += "ALTER TABLE learner DROP COLUMN volatility_evidence;";
  if (version < 4) sql += "ALTER TABLE categories DROP COLUMN joints;";
  if (version < 3) sql += "ALTER TABLE learner DROP COLUMN world_changes;";
  sql += "UPDATE meta SET value = '" + std::to_string(version) + "' WHERE key = 'version';";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

// The state as a store of `version` holds it: what it had no column for is 0 or none.
LearnerState asVersion(LearnerState state, int version) {
  if (version < 10) state.last_surprised = kNoCategory;
  if (version < 8) {
    for (Category& c : state.categories) {
      std::fill(c.estimates.begin(), c.estimates.end(), 0.0);
      std::fill(c.rewarded.begin(), c.rewarded.end(), 0u);
    }
  }
  if (version < 7) {
    for (Category& c : state.categories) c.first_seen = c.last_seen = 0;
  }
  if (version < 6) {
    state.rewards_heard = 0;
    state.lapses_seen = 0;
    for (Category& c : state.categories) {
      std::fill(c.confirmations.begin(), c.confirmations.end(), 0u);
      std::fill(c.doubted.begin(), c.doubted.end(), std::uint8_t{0});
    }
  }
  if (version < 5) state.volatility_evidence = 0.0;
  if (version < 4) {
    for (Category& c : state.categories) c.joints.clear();
  }
  if (version < 3) state.world_changes = 0;
  return state;
}

// A learner whose world changed twice, as a version 2 store held it: without the count.
TEST(KnowledgeTables, AVersion2StoreGetsTheWorldChangeCountOnOpen) {
  const fs::path dir = scratch("migrate2");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 21, &store);
  }
  makeVersion(path, 2);
  const LearnerState expected = asVersion(learner.state(), 2);
  {
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), expected);
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 2);
  }
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(scalar(path, "SELECT world_changes FROM learner"), 0);
  fs::remove_all(dir);
}

// A learner of the joint fit test, as a version 3 store held it: without its joints, so its
// categories admit what the paper's fit test admits.
TEST(KnowledgeTables, AVersion3StoreGetsTheJointsColumnOnOpen) {
  const fs::path dir = scratch("migrate3");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 23, &store);
  }
  ASSERT_FALSE(learner.state().categories.front().joints.empty());
  makeVersion(path, 3);
  const LearnerState expected = asVersion(learner.state(), 3);
  {
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), expected);
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 3);
  }
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM categories WHERE joints = '[]'"),
            static_cast<double>(expected.categories.size()));
  fs::remove_all(dir);
}

// A learner that weighs how volatile its world is, as a version 4 store held it: without the
// evidence, which it then weighs again from 0 (its prior odds).
TEST(KnowledgeTables, AVersion4StoreGetsTheVolatilityEvidenceOnOpen) {
  const fs::path dir = scratch("migrate4");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 23, &store);
  }
  ASSERT_NE(learner.state().volatility_evidence, 0.0);
  makeVersion(path, 4);
  const LearnerState expected = asVersion(learner.state(), 4);
  {
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), expected);
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 4);
  }
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(scalar(path, "SELECT volatility_evidence FROM learner"), 0.0);
  fs::remove_all(dir);
}

// A learner that doubts lapses, as a version 5 store held it: without its counts of rewards,
// lapses and confirmations, which it then counts again from 0, believing until it sees lapses.
TEST(KnowledgeTables, AVersion5StoreGetsTheLapseCountsOnOpen) {
  const fs::path dir = scratch("migrate5");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 23, &store);
  }
  ASSERT_NE(learner.state().rewards_heard, 0u);
  makeVersion(path, 5);
  const LearnerState expected = asVersion(learner.state(), 5);
  ASSERT_NE(expected, learner.state());
  {
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), expected);
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 5);
  }
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(scalar(path, "SELECT SUM(confirmations) FROM experiences"), 0.0);
  // The migrated store keeps what the learner counts from now on.
  Learner resumed = Learner::fromState(store->currentState()).value();
  learn(resumed, 10, 29, &*store);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->currentState(), resumed.state());
  EXPECT_GT(scalar(path, "SELECT rewards_heard FROM learner"), 0.0);
  fs::remove_all(dir);
}

// A learner that decays, as a version 6 store held it: without the steps its categories were
// seen at, which it then counts from the step it is restored at.
TEST(KnowledgeTables, AVersion6StoreGetsTheSeenStepsOnOpen) {
  const fs::path dir = scratch("migrate6");
  const std::string path = (dir / "kb.db").string();
  LearnerOptions decaying = freshLearner().options();
  decaying.decay = Decay::Unseen;
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), decaying, 7).value();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 31, &store);
  }
  makeVersion(path, 6);
  const LearnerState expected = asVersion(learner.state(), 6);
  ASSERT_NE(expected, learner.state());
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  Learner resumed = Learner::fromState(store->currentState()).value();
  for (CategoryId id : resumed.categoryIds()) {
    EXPECT_EQ(resumed.findCategory(id)->last_seen, resumed.step()) << id;
  }
  learn(resumed, 10, 37, &*store);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->currentState(), resumed.state());
  EXPECT_GT(scalar(path, "SELECT MAX(last_seen) FROM categories"), 40.0);
  fs::remove_all(dir);
}

// A learner that keeps reward estimates, as a version 7 store held it: without them, so that
// each experience stands for its sign until it is rewarded again.
TEST(KnowledgeTables, AVersion7StoreGetsTheRewardEstimatesOnOpen) {
  const fs::path dir = scratch("migrate7");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 40, 41, &store);
  }
  makeVersion(path, 7);
  const LearnerState expected = asVersion(learner.state(), 7);
  ASSERT_NE(expected, learner.state());
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  Learner resumed = Learner::fromState(store->currentState()).value();
  learn(resumed, 10, 43, &*store);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->currentState(), resumed.state());
  EXPECT_GT(scalar(path, "SELECT SUM(rewarded) FROM experiences"), 0.0);
  fs::remove_all(dir);
}

// A version 8 file held one task: it becomes the file's task "main", its episodes that task's.
TEST(KnowledgeTables, AVersion8StoreBecomesItsOneTaskOnOpen) {
  const fs::path dir = scratch("migrate8");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  const LearnerState initial = learner.state();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 30, 45, &store);
  }
  makeVersion(path, 8);
  {
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->currentState(), learner.state());
    EXPECT_EQ(reader->task(), kFirstTask);
    EXPECT_EQ(reader->tasks().value().size(), 1u);
    EXPECT_FALSE(KnowledgeStore::open(path, StoreAccess::ReadOnly, {}, "other").ok());
    EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), 8);
  }
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  EXPECT_EQ(store->currentState(), learner.state());
  EXPECT_EQ(store->initialState(), initial);
  EXPECT_EQ(store->episodeCount(), 30);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM tasks WHERE name = 'main'"), 1);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM episodes WHERE task = 'main'"), 30);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM meta WHERE key = 'initial_state'"), 0);
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM categories WHERE task = 'main'"),
            static_cast<double>(learner.categoryCount()));
  learn(learner, 5, 46, &*store);
  ASSERT_TRUE(store->addTask("second", initial).ok());
  EXPECT_EQ(store->tasks().value().size(), 2u);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly).value().currentState(),
            learner.state());
  fs::remove_all(dir);
}

// A learner that hears a category's surprise once, as a version 9 store held it: without the
// category last surprised, so that the next surprise is heard in full.
TEST(KnowledgeTables, AVersion9StoreGetsTheLastSurprisedCategoryOnOpen) {
  const fs::path dir = scratch("migrate9");
  const std::string path = (dir / "kb.db").string();
  // Doubted rewards heard at once (not D62's reading), so that some category is the last
  // surprised when the stream ends.
  LearnerOptions options = LearnerOptions::defaults();
  options.doubted_surprise = DoubtedSurprise::Counts;
  Learner learner = freshLearner(options);
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 60, 47, &store, 0.2);
  }
  ASSERT_NE(learner.state().last_surprised, kNoCategory);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly).value().currentState(),
            learner.state());
  makeVersion(path, 9);
  const LearnerState expected = asVersion(learner.state(), 9);
  auto store = KnowledgeStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->currentState(), expected);
  EXPECT_EQ(scalar(path, "SELECT value FROM meta WHERE key = 'version'"), KnowledgeStore::kVersion);
  Learner resumed = Learner::fromState(store->currentState()).value();
  learn(resumed, 10, 49, &*store, 0.2);
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->currentState(), resumed.state());
  fs::remove_all(dir);
}

TEST(KnowledgeTables, ADamagedTableIsRefusedAndLeftAlone) {
  const fs::path dir = scratch("damaged");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create(path, learner.state()).value();
    learn(learner, 30, 5, &store);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DELETE FROM intervals WHERE characteristic = 'red'", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const double intervals = scalar(path, "SELECT COUNT(*) FROM intervals");
  auto refused = KnowledgeStore::open(path);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("lacks intervals"), std::string::npos)
      << refused.error().message;
  EXPECT_EQ(scalar(path, "SELECT COUNT(*) FROM intervals"), intervals);
  fs::remove_all(dir);
}

// Options drawn so that splits, merges, relearning, world changes and restarts all happen.
LearnerOptions drawnOptions(Rng& rng) {
  LearnerOptions options =
      rng.bernoulli(0.5) ? LearnerOptions::defaults() : LearnerOptions::relearning();
  options.theta_mc = -0.2 + 1.2 * rng.uniform01();
  options.rho_ra = rng.bernoulli(0.3) ? 0.2 : 0.0;
  options.world_change_categories = static_cast<WorldChangeCategories>(rng.uniformIndex(2));
  options.change_hazard = rng.bernoulli(0.5) ? 0.01 : 0.3;
  options.change_attention = static_cast<ChangeAttention>(rng.uniformIndex(2));
  options.untried_ties = static_cast<UntriedTies>(rng.uniformIndex(2));
  options.contradiction = static_cast<Contradiction>(rng.uniformIndex(3));
  options.merge_evidence = static_cast<MergeEvidence>(rng.uniformIndex(4));
  // Categories that fade within 150 steps: the store must delete them.
  options.decay = static_cast<Decay>(rng.uniformIndex(2));
  options.decay_risk = 0.01;
  return options;
}

// A step writes only the categories it touched: after every step of random streams, under
// random options and rewards that change their rule, the store holds the learner's state,
// in memory and in the file.
TEST(KnowledgeTables, StepsWrittenIncrementallyKeepTheWholeState) {
  const fs::path dir = scratch("incremental");
  Rng rng(99);
  std::size_t faded = 0;  // categories the store had to delete because they faded
  for (int run = 0; run < 12; ++run) {
    const std::string path = (dir / ("kb" + std::to_string(run) + ".db")).string();
    Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                      drawnOptions(rng), rng.uniformIndex(1000))
                          .value();
    auto store = KnowledgeStore::create(path, learner.state()).value();
    std::size_t rule_shift = 0;
    for (int step = 0; step < 150; ++step) {
      if (step % 50 == 49) rule_shift = rng.uniformIndex(3);
      std::vector<double> values(6, 0.0);
      const std::size_t color = rng.uniformIndex(4);
      values[color] = rng.bernoulli(0.5) ? 1.0 : 0.6 + 0.4 * rng.uniform01();
      values[(color + 1) % 4] = 1.0 - values[color];
      values[4 + rng.uniformIndex(2)] = 1.0;
      Episode episode;
      episode.source = "test";
      episode.features = values;
      episode.decision = learner.perceive(values).value();
      episode.performed = episode.decision.action;
      const ActionId right = (color + rule_shift + (values[4] > 0 ? 1 : 0)) % 3;
      episode.reward = episode.performed == right ? 1.0 : -1.0;
      faded += learner.reward(episode.decision, episode.reward).value().faded;
      ASSERT_TRUE(store.recordStep(learner, episode).ok());
      ASSERT_EQ(store.currentState(), learner.state()) << "run " << run << ", step " << step;
    }
    EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly).value().currentState(),
              learner.state())
        << run;
  }
  EXPECT_GT(faded, 0u) << "no run let a category fade";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hybridcat::io
