#include "knowledge_tables.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/knowledge/weights.h"
#include "sqlite_database.h"

namespace hybridcat::io::detail {
namespace {

using nlohmann::json;
using namespace knowledge;

Error failed(sqlite3* db, const std::string& what) {
  return Error{ErrorCode::IoError, what + ": " + sqlite3_errmsg(db)};
}

Error damaged(const std::string& what, const std::string& why) {
  return Error{ErrorCode::InvalidInput, what + ": damaged: " + why};
}

// The statements that write one category, prepared once per synchronisation.
struct CategoryWriter {
  sqlite3* db;
  const std::string& task;
  const LearnerState& header;
  Statement remove_category{db, "DELETE FROM categories WHERE id = ? AND task = ?"};
  Statement remove_vectors{db, "DELETE FROM interval_vectors WHERE category = ? AND task = ?"};
  Statement remove_intervals{db, "DELETE FROM intervals WHERE category = ? AND task = ?"};
  Statement remove_experiences{db, "DELETE FROM experiences WHERE category = ? AND task = ?"};
  Statement insert_category{db,
                            "INSERT INTO categories (id, objects, joints, first_seen, last_seen, "
                            "task) VALUES (?, ?, ?, ?, ?, ?)"};
  Statement insert_vector{db,
                          "INSERT INTO interval_vectors (category, feature, vector, count, task) "
                          "VALUES (?, ?, ?, ?, ?)"};
  Statement insert_interval{db,
                            "INSERT INTO intervals (category, feature, vector, characteristic, "
                            "lower, upper, task) VALUES (?, ?, ?, ?, ?, ?, ?)"};
  Statement insert_experience{
      db,
      "INSERT INTO experiences (category, action, experience, contradictions, confirmations, "
      "doubted, estimate, rewarded, task) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"};

  static bool run(Statement& statement) {
    const bool done = statement.step() == SQLITE_DONE;
    statement.reset();
    return done;
  }

  bool remove(CategoryId id) {
    for (Statement* s :
         {&remove_category, &remove_vectors, &remove_intervals, &remove_experiences}) {
      s->bind(1, static_cast<std::int64_t>(id));
      s->bind(2, task);
      if (!run(*s)) return false;
    }
    return true;
  }

  bool insert(const Category& c) {
    const auto id = static_cast<std::int64_t>(c.id);
    insert_category.bind(1, id);
    insert_category.bind(2, c.objects);
    insert_category.bind(3, jointsToJson(c.joints).dump());
    insert_category.bind(4, static_cast<std::int64_t>(c.first_seen));
    insert_category.bind(5, static_cast<std::int64_t>(c.last_seen));
    insert_category.bind(6, task);
    if (!run(insert_category)) return false;
    for (std::size_t f = 0; f < c.features.size(); ++f) {
      const Feature& feature = header.schema.feature(f);
      for (std::size_t v = 0; v < c.features[f].size(); ++v) {
        const IntervalVector& vector = c.features[f][v];
        insert_vector.bind(1, id);
        insert_vector.bind(2, feature.name);
        insert_vector.bind(3, static_cast<std::int64_t>(v));
        insert_vector.bind(4, vector.count);
        insert_vector.bind(5, task);
        if (!run(insert_vector)) return false;
        for (std::size_t k = 0; k < vector.bounds.size(); ++k) {
          insert_interval.bind(1, id);
          insert_interval.bind(2, feature.name);
          insert_interval.bind(3, static_cast<std::int64_t>(v));
          insert_interval.bind(4, feature.characteristics.at(k));
          insert_interval.bindReal(5, vector.bounds[k].lower);
          insert_interval.bindReal(6, vector.bounds[k].upper);
          insert_interval.bind(7, task);
          if (!run(insert_interval)) return false;
        }
      }
    }
    for (std::size_t a = 0; a < c.experiences.size(); ++a) {
      const auto count = [a](const auto& counts) -> std::int64_t {
        return a < counts.size() ? static_cast<std::int64_t>(counts[a]) : 0;
      };
      const std::int64_t contradictions = count(c.contradictions);
      const std::int64_t confirmations = count(c.confirmations);
      const std::int64_t doubted = count(c.doubted);
      const std::int64_t rewarded = count(c.rewarded);
      if (c.experiences[a] == Experience::None && contradictions == 0 && confirmations == 0 &&
          doubted == 0 && rewarded == 0) {
        continue;
      }
      insert_experience.bind(1, id);
      insert_experience.bind(2, header.actions.name(a));
      insert_experience.bind(3, std::string(toString(c.experiences[a])));
      insert_experience.bind(4, contradictions);
      insert_experience.bind(5, confirmations);
      insert_experience.bind(6, doubted);
      insert_experience.bindReal(7, rewarded > 0 ? c.estimates[a] : 0.0);
      insert_experience.bind(8, rewarded);
      insert_experience.bind(9, task);
      if (!run(insert_experience)) return false;
    }
    return true;
  }
};

}  // namespace

const char* const kKnowledgeTablesSql = R"sql(
CREATE TABLE tasks (name TEXT PRIMARY KEY, position INTEGER NOT NULL UNIQUE, created TEXT NOT NULL,
                    initial_state TEXT NOT NULL, base_state TEXT,
                    base_episode INTEGER NOT NULL DEFAULT 0);
CREATE TABLE learner (task TEXT PRIMARY KEY, step INTEGER NOT NULL,
                      next_id INTEGER NOT NULL, rng TEXT NOT NULL,
                      hypothesis_scores TEXT NOT NULL, change_evidence REAL NOT NULL,
                      world_changes INTEGER NOT NULL DEFAULT 0,
                      volatility_evidence REAL NOT NULL DEFAULT 0,
                      rewards_heard INTEGER NOT NULL DEFAULT 0,
                      lapses_seen INTEGER NOT NULL DEFAULT 0,
                      last_surprised INTEGER NOT NULL DEFAULT 0);
CREATE TABLE options (task TEXT NOT NULL, name TEXT NOT NULL, value TEXT NOT NULL,
                      PRIMARY KEY (task, name)) WITHOUT ROWID;
CREATE TABLE weights (task TEXT NOT NULL, position INTEGER NOT NULL, attribute TEXT NOT NULL,
                      value REAL NOT NULL, PRIMARY KEY (task, position),
                      UNIQUE (task, attribute)) WITHOUT ROWID;
CREATE TABLE categories (task TEXT NOT NULL, id INTEGER NOT NULL, objects INTEGER NOT NULL,
                         joints TEXT NOT NULL DEFAULT '[]',
                         first_seen INTEGER NOT NULL DEFAULT 0,
                         last_seen INTEGER NOT NULL DEFAULT 0,
                         PRIMARY KEY (task, id)) WITHOUT ROWID;
CREATE TABLE interval_vectors (task TEXT NOT NULL, category INTEGER NOT NULL,
                               feature TEXT NOT NULL, vector INTEGER NOT NULL,
                               count INTEGER NOT NULL,
                               PRIMARY KEY (task, category, feature, vector)) WITHOUT ROWID;
CREATE TABLE intervals (task TEXT NOT NULL, category INTEGER NOT NULL, feature TEXT NOT NULL,
                        vector INTEGER NOT NULL, characteristic TEXT NOT NULL,
                        lower REAL NOT NULL, upper REAL NOT NULL,
                        PRIMARY KEY (task, category, feature, vector, characteristic))
                        WITHOUT ROWID;
CREATE TABLE experiences (task TEXT NOT NULL, category INTEGER NOT NULL, action TEXT NOT NULL,
                          experience TEXT NOT NULL, contradictions INTEGER NOT NULL,
                          confirmations INTEGER NOT NULL DEFAULT 0,
                          doubted INTEGER NOT NULL DEFAULT 0,
                          estimate REAL NOT NULL DEFAULT 0,
                          rewarded INTEGER NOT NULL DEFAULT 0,
                          PRIMARY KEY (task, category, action)) WITHOUT ROWID;
)sql";

const std::vector<TableColumns>& knowledgeTablesBeforeTasks() {
  static const std::vector<TableColumns> tables{
      {"learner",
       "step, next_id, rng, hypothesis_scores, change_evidence, world_changes, "
       "volatility_evidence, rewards_heard, lapses_seen"},
      {"options", "name, value"},
      {"weights", "position, attribute, value"},
      {"categories", "id, objects, joints, first_seen, last_seen"},
      {"interval_vectors", "category, feature, vector, count"},
      {"intervals", "category, feature, vector, characteristic, lower, upper"},
      {"experiences",
       "category, action, experience, contradictions, confirmations, doubted, estimate, "
       "rewarded"}};
  return tables;
}

Status writeLearnerRow(sqlite3* db,
                       const std::string& task,
                       const LearnerState& state,
                       bool with_options,
                       const std::string& what) {
  Statement learner(db,
                    "INSERT OR REPLACE INTO learner (step, next_id, rng, hypothesis_scores, "
                    "change_evidence, world_changes, volatility_evidence, rewards_heard, "
                    "lapses_seen, last_surprised, task) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  learner.bind(1, static_cast<std::int64_t>(state.step));
  learner.bind(2, static_cast<std::int64_t>(state.next_id));
  learner.bind(3, state.rng);
  learner.bind(4, json(state.hypothesis_scores).dump());
  learner.bindReal(5, state.change_evidence);
  learner.bind(6, static_cast<std::int64_t>(state.world_changes));
  learner.bindReal(7, state.volatility_evidence);
  learner.bind(8, static_cast<std::int64_t>(state.rewards_heard));
  learner.bind(9, static_cast<std::int64_t>(state.lapses_seen));
  learner.bind(10, static_cast<std::int64_t>(state.last_surprised));
  learner.bind(11, task);
  if (learner.step() != SQLITE_DONE) return failed(db, what);
  const auto names = weightNames(state.schema);
  Statement weight(db,
                   "INSERT OR REPLACE INTO weights (position, attribute, value, task) VALUES (?, "
                   "?, ?, ?)");
  for (std::size_t i = 0; i < state.weights.size() && i < names.size(); ++i) {
    weight.bind(1, static_cast<std::int64_t>(i));
    weight.bind(2, names[i]);
    weight.bindReal(3, state.weights[i]);
    weight.bind(4, task);
    if (weight.step() != SQLITE_DONE) return failed(db, what);
    weight.reset();
  }
  if (!with_options) return Ok{};
  Statement clear(db, "DELETE FROM options WHERE task = ?");
  clear.bind(1, task);
  if (clear.step() != SQLITE_DONE) return failed(db, what);
  Statement option(db, "INSERT INTO options (name, value, task) VALUES (?, ?, ?)");
  const json options = optionsToJson(state.options);
  for (auto it = options.begin(); it != options.end(); ++it) {
    option.bind(1, it.key());
    option.bind(2, it->is_string() ? it->get<std::string>() : it->dump());
    option.bind(3, task);
    if (option.step() != SQLITE_DONE) return failed(db, what);
    option.reset();
  }
  return Ok{};
}

Status syncCategories(sqlite3* db,
                      const std::string& task,
                      const LearnerState& header,
                      std::vector<Category>& stored,
                      std::span<const Category* const> now,
                      const std::string& what) {
  CategoryWriter writer{db, task, header};
  std::vector<Category> next;
  next.reserve(now.size());
  std::size_t old = 0;
  for (const Category* category : now) {
    while (old < stored.size() && stored[old].id < category->id) {
      if (!writer.remove(stored[old++].id)) return failed(db, what);
    }
    if (old < stored.size() && stored[old].id == category->id) {
      const bool same = stored[old] == *category;
      if (!same && !(writer.remove(category->id) && writer.insert(*category))) {
        return failed(db, what);
      }
      if (same) {
        next.push_back(std::move(stored[old]));
      } else {
        next.push_back(*category);
      }
      ++old;
    } else {
      if (!writer.insert(*category)) return failed(db, what);
      next.push_back(*category);
    }
  }
  for (; old < stored.size(); ++old) {
    if (!writer.remove(stored[old].id)) return failed(db, what);
  }
  stored = std::move(next);
  return Ok{};
}

Status syncTouchedCategories(sqlite3* db,
                             const std::string& task,
                             const LearnerState& header,
                             std::vector<Category>& stored,
                             std::span<const CategoryId> touched,
                             const Learner& learner,
                             const std::string& what) {
  CategoryWriter writer{db, task, header};
  for (CategoryId id : touched) {
    const auto at = std::lower_bound(stored.begin(), stored.end(), id,
                                     [](const Category& c, CategoryId i) { return c.id < i; });
    const bool was = at != stored.end() && at->id == id;
    const Category* now = learner.findCategory(id);
    if (was && now && *at == *now) continue;
    if (was && !writer.remove(id)) return failed(db, what);
    if (now && !writer.insert(*now)) return failed(db, what);
    if (was && now) {
      *at = *now;
    } else if (was) {
      stored.erase(at);
    } else if (now) {
      stored.insert(at, *now);
    }
  }
  return Ok{};
}

Result<LearnerState> readKnowledgeTables(sqlite3* db,
                                         const std::string& task,
                                         const LearnerState& header,
                                         const std::string& what,
                                         int store_version) {
  LearnerState state = header;
  state.categories.clear();
  // Before version 9 a file held one task and its tables had no task column.
  const bool tasked = store_version >= 9;
  const std::string only = tasked ? " WHERE task = ?" : "";
  auto bindTask = [&](Statement& statement) {
    if (tasked) statement.bind(1, task);
  };
  {
    const std::string sql =
        std::string("SELECT step, next_id, rng, hypothesis_scores, change_evidence, ") +
        (store_version < 3 ? "0" : "world_changes") + ", " +
        (store_version < 5 ? "0.0" : "volatility_evidence") + ", " +
        (store_version < 6 ? "0, 0" : "rewards_heard, lapses_seen") + ", " +
        (store_version < 10 ? "0" : "last_surprised") + " FROM learner" +
        (tasked ? only : " WHERE id = 1");
    Statement learner(db, sql.c_str());
    bindTask(learner);
    if (!learner.prepared() || learner.step() != SQLITE_ROW) {
      return damaged(what, "no learner row");
    }
    if (learner.integer(0) < 0 || learner.integer(1) < 1 || learner.integer(5) < 0 ||
        learner.integer(7) < 0 || learner.integer(8) < 0 || learner.integer(9) < 0) {
      return damaged(what, "negative step counters");
    }
    state.step = static_cast<std::uint64_t>(learner.integer(0));
    state.next_id = static_cast<CategoryId>(learner.integer(1));
    state.rng = learner.text(2);
    try {
      state.hypothesis_scores = json::parse(learner.text(3)).get<std::vector<double>>();
    } catch (const json::exception&) {
      return damaged(what, "the hypothesis scores are not a list of numbers");
    }
    state.change_evidence = learner.real(4);
    state.world_changes = static_cast<std::uint64_t>(learner.integer(5));
    state.volatility_evidence = learner.real(6);
    state.rewards_heard = static_cast<std::uint64_t>(learner.integer(7));
    state.lapses_seen = static_cast<std::uint64_t>(learner.integer(8));
    state.last_surprised = static_cast<CategoryId>(learner.integer(9));
  }
  {
    json options = json::object();
    Statement select(db, ("SELECT name, value FROM options" + only).c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) options[select.text(0)] = select.text(1);
    auto parsed = optionsFromJson(options, LearnerOptions::reference());
    if (!parsed) return damaged(what, parsed.error().message);
    state.options = *parsed;
  }
  {
    state.weights.clear();
    Statement select(db, ("SELECT value FROM weights" + only + " ORDER BY position").c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) state.weights.push_back(select.real(0));
  }
  const Schema& schema = state.schema;
  std::map<CategoryId, Category> categories;
  {
    const std::string sql = std::string("SELECT id, objects, ") +
                            (store_version < 4 ? "'[]'" : "joints") + ", " +
                            (store_version < 7 ? "0, 0" : "first_seen, last_seen") +
                            " FROM categories" + only + " ORDER BY id";
    Statement select(db, sql.c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) {
      Category c;
      c.id = static_cast<CategoryId>(select.integer(0));
      c.objects = select.integer(1);
      const json joints = json::parse(select.text(2), nullptr, false);
      auto parsed = jointsFromJson(joints);
      if (joints.is_discarded() || !parsed) {
        return damaged(
            what, "the joints of category " + std::to_string(c.id) + " are not a list of joints");
      }
      c.joints = std::move(*parsed);
      c.first_seen = static_cast<std::uint64_t>(select.integer(3));
      c.last_seen = static_cast<std::uint64_t>(select.integer(4));
      c.features.resize(schema.featureCount());
      c.experiences.assign(state.actions.size(), Experience::None);
      c.contradictions.assign(state.actions.size(), 0);
      c.confirmations.assign(state.actions.size(), 0);
      c.doubted.assign(state.actions.size(), 0);
      c.estimates.assign(state.actions.size(), 0.0);
      c.rewarded.assign(state.actions.size(), 0);
      categories.emplace(c.id, std::move(c));
    }
  }
  auto category = [&](std::int64_t id) -> Category* {
    const auto it = categories.find(static_cast<CategoryId>(id));
    return it == categories.end() ? nullptr : &it->second;
  };
  auto feature = [&](const std::string& name) -> std::optional<std::size_t> {
    return schema.findFeature(name);
  };
  {
    Statement select(db, ("SELECT category, feature, vector, count FROM interval_vectors" + only +
                          " ORDER BY category, feature, vector")
                             .c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) {
      Category* c = category(select.integer(0));
      const auto f = feature(select.text(1));
      const std::int64_t index = select.integer(2);
      if (!c || !f) return damaged(what, "an interval vector of no known category");
      auto& vectors = c->features[*f];
      // In order, so every vector but the next one is already there.
      if (index < 0 || static_cast<std::size_t>(index) != vectors.size()) {
        return damaged(what, "the interval vectors of category " + std::to_string(c->id) +
                                 " are not numbered 0, 1, ...");
      }
      IntervalVector& vector = vectors.emplace_back();
      vector.count = select.integer(3);
      vector.bounds.assign(schema.width(*f), Interval{1.0, 0.0});
    }
  }
  {
    Statement select(
        db, ("SELECT category, feature, vector, characteristic, lower, upper FROM intervals" + only)
                .c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) {
      Category* c = category(select.integer(0));
      const auto f = feature(select.text(1));
      const std::int64_t index = select.integer(2);
      if (!c || !f || index < 0 || static_cast<std::size_t>(index) >= c->features[*f].size()) {
        return damaged(what, "an interval of no known interval vector");
      }
      const auto& names = schema.feature(*f).characteristics;
      const auto k = static_cast<std::size_t>(
          std::find(names.begin(), names.end(), select.text(3)) - names.begin());
      if (k == names.size()) {
        return damaged(what, "an interval of unknown characteristic '" + select.text(3) + "'");
      }
      c->features[*f][static_cast<std::size_t>(index)].bounds[k] = {select.real(4), select.real(5)};
    }
  }
  {
    const std::string sql = std::string("SELECT category, action, experience, contradictions, ") +
                            (store_version < 6 ? "0, 0" : "confirmations, doubted") + ", " +
                            (store_version < 8 ? "0.0, 0" : "estimate, rewarded") +
                            " FROM experiences" + only;
    Statement select(db, sql.c_str());
    bindTask(select);
    while (select.step() == SQLITE_ROW) {
      Category* c = category(select.integer(0));
      auto action = state.actions.lookup(select.text(1));
      auto experience = parseExperience(select.text(2));
      if (!c || !action || !experience || select.integer(3) < 0 || select.integer(4) < 0 ||
          select.integer(5) < 0 || select.integer(5) > 1 || select.integer(7) < 0) {
        return damaged(what, "an experience of no known category, action or kind");
      }
      c->experiences[*action] = *experience;
      c->contradictions[*action] = static_cast<std::uint32_t>(select.integer(3));
      c->confirmations[*action] = static_cast<std::uint32_t>(select.integer(4));
      c->doubted[*action] = static_cast<std::uint8_t>(select.integer(5));
      c->estimates[*action] = select.real(6);
      c->rewarded[*action] = static_cast<std::uint32_t>(select.integer(7));
    }
  }
  for (auto& [id, c] : categories) {
    for (const auto& vectors : c.features) {
      for (const IntervalVector& v : vectors) {
        if (v.bounds.empty() || std::any_of(v.bounds.begin(), v.bounds.end(),
                                            [](const Interval& i) { return i.lower > i.upper; })) {
          return damaged(what, "category " + std::to_string(id) + " lacks intervals");
        }
      }
    }
    state.categories.push_back(std::move(c));
  }
  return state;
}

}  // namespace hybridcat::io::detail
