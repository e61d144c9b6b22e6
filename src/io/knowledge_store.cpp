#include "hybridcat/io/knowledge_store.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <optional>

#include "../core/name_rules.h"
#include "hybridcat/core/provenance.h"
#include "hybridcat/io/knowledge_json.h"
#include "knowledge_tables.h"
#include "sqlite_database.h"
#include "writer_lock.h"

namespace hybridcat::io {
namespace {

using detail::execute;
using detail::Statement;
using nlohmann::json;
using namespace knowledge;

constexpr const char* kStoreFormat = "hybridcat-store";

// Version 1 kept the knowledge as one JSON text in a table `knowledge`; version 2 keeps it in
// the tables of knowledge_tables.h, written incrementally; version 3 adds the learner's count
// of world changes, version 4 the categories' joints, version 5 the learner's evidence of a
// volatile world; version 6 to 8 columns (see migrate()); version 9 the tasks: a file holds
// several, each with its own learner and episodes, and every knowledge table and the log a
// task column; version 10 the category whose surprise the change evidence last heard.
constexpr const char* kMetaSql = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
)sql";
constexpr const char* kEpisodesSql = R"sql(
CREATE TABLE episodes (id INTEGER PRIMARY KEY, time TEXT NOT NULL, source TEXT NOT NULL,
                       features TEXT NOT NULL, decision TEXT NOT NULL, performed TEXT NOT NULL,
                       reward TEXT NOT NULL, events TEXT NOT NULL, correct_action TEXT,
                       request_id TEXT, task TEXT NOT NULL);
CREATE UNIQUE INDEX episodes_by_request ON episodes (task, request_id);
)sql";
// What a version 8 or older file becomes: its one task, named kFirstTask, in the tables of
// version 9; run after the columns of version 8 are there.
constexpr const char* kEpisodesTaskSql = R"sql(
ALTER TABLE episodes ADD COLUMN task TEXT NOT NULL DEFAULT 'main';
DROP INDEX IF EXISTS episodes_by_request;
CREATE UNIQUE INDEX episodes_by_request ON episodes (task, request_id);
)sql";

Error badTaskName(const std::string& path, const std::string& name, const std::string& why) {
  return Error{ErrorCode::InvalidArgument, path + ": task name '" + name + "': " + why};
}

// A task is named as an action is, so it reads in tables and on the command line.
Status checkTaskName(const std::string& path, const std::string& name) {
  if (const std::string problem = hybridcat::detail::nameProblem(name, false); !problem.empty()) {
    return badTaskName(path, name, problem);
  }
  return Ok{};
}

bool fileExists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

Error storeError(const std::string& path, const std::string& what) {
  return Error{ErrorCode::IoError, path + ": " + what};
}

// What a creation of `path` builds under before linking it into place: a name of this
// process's own, so that two processes creating one file at once never write into each other's.
constexpr const char* kBuildingMark = ".creating-";

std::string buildingName(const std::string& path) {
  return path + kBuildingMark + std::to_string(::getpid());
}

// Removes what a creation of `path` by a process that no longer runs left behind (a crash
// between building and linking): its file and SQLite's log files beside it.
void removeAbandonedBuilds(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + kBuildingMark;
  std::error_code error;
  std::vector<std::filesystem::path> abandoned;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0) continue;
    const long pid = std::strtol(rest.substr(0, digits).c_str(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      abandoned.push_back(entry.path());
    }
  }
  for (const auto& file : abandoned) std::filesystem::remove(file, error);
}

// Whether the folder that holds `path` takes new files: SQLite keeps its lock and log files
// beside a store, and a read-only medium (a share mounted read-only, a copied disk) takes none.
bool folderWritable(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  return ::access(folder.c_str(), W_OK) == 0;
}

// The URI of a store SQLite opens as immutable: nothing, not even a lock, is written beside it.
std::string immutableUri(const std::string& path) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '?' || c == '#' || c == '%') {
      static constexpr char kHex[] = "0123456789ABCDEF";
      const auto byte = static_cast<unsigned char>(c);
      uri.append("%").push_back(kHex[byte >> 4]);
      uri.push_back(kHex[byte & 0xF]);
    } else {
      uri.push_back(c);
    }
  }
  return uri + "?immutable=1";
}

// The categories of `state` by id, as the tables are kept.
std::vector<const Category*> byId(const LearnerState& state) {
  std::vector<const Category*> categories;
  for (const Category& c : state.categories) categories.push_back(&c);
  std::sort(categories.begin(), categories.end(),
            [](const Category* a, const Category* b) { return a->id < b->id; });
  return categories;
}

Status createTables(sqlite3* db, const std::string& what) {
  for (const char* sql : {kMetaSql, detail::kKnowledgeTablesSql, kEpisodesSql}) {
    if (auto s = execute(db, sql, what); !s) return s;
  }
  return Ok{};
}

}  // namespace

struct KnowledgeStore::Impl {
  std::optional<detail::WriterLock> lock;  // released last, after the database is closed
  bool read_only = false;
  int version = kVersion;  // of the file; a reader leaves a version 1 file as it is
  std::string path;
  std::string task = kFirstTask;  // the task this store reads and writes
  sqlite3* db = nullptr;
  LearnerState initial;
  LearnerState base;  // == initial until an import
  std::int64_t base_episode = 0;
  // The current state as the tables hold it: everything but the categories, and the
  // categories by id, so that a step compares and writes only those that changed.
  LearnerState header;
  std::vector<Category> categories;

  ~Impl() {
    if (db) sqlite3_close(db);
  }

  Status configure() {
    // Another task's writer may hold the file for a transaction at any moment: wait for it,
    // also for the first statement.
    sqlite3_busy_timeout(db, 5000);
    // WAL with synchronous=FULL: a commit is durable when it returns, and readers never see a
    // half-written step.
    if (auto s = execute(db, "PRAGMA journal_mode=WAL;", path); !s) return s;
    if (auto s = execute(db, "PRAGMA synchronous=FULL;", path); !s) return s;
    return Ok{};
  }

  LearnerState current() const {
    LearnerState state = header;
    state.categories = categories;
    return state;
  }

  // A whole state (a new store, an import, an undo, a migration), inside a transaction.
  Status writeState(const LearnerState& state) {
    LearnerState top = state;
    top.categories.clear();
    if (auto s = detail::writeLearnerRow(db, task, top, true, path); !s) return s;
    const auto now = byId(state);
    if (auto s = detail::syncCategories(db, task, top, categories, now, path); !s) return s;
    header = std::move(top);
    return Ok{};
  }

  // A version 1 store gets the tables of version 2 in one transaction: after a crash it is
  // either still version 1 or wholly version 2.
  Status migrateFromVersion1(const LearnerState& current) {
    if (auto s = execute(db, "BEGIN IMMEDIATE;", path); !s) return s;
    auto failed = [&](const Error& error) {
      detail::rollback(db);
      categories.clear();
      return Error{error.code, error.message + " (migrating the store to version " +
                                   std::to_string(kVersion) + "; the file was left unchanged)"};
    };
    if (auto s = execute(db, detail::kKnowledgeTablesSql, path); !s) return failed(s.error());
    if (auto s = execute(db, "ALTER TABLE episodes ADD COLUMN request_id TEXT;", path); !s) {
      return failed(s.error());
    }
    if (auto s = execute(db, kEpisodesTaskSql, path); !s) return failed(s.error());
    if (auto s = moveTaskOutOfMeta(); !s) return failed(s.error());
    if (auto s = writeState(current); !s) return failed(s.error());
    if (auto s = execute(db, "DROP TABLE knowledge;", path); !s) return failed(s.error());
    Statement update(db, "UPDATE meta SET value = ? WHERE key = 'version'");
    update.bind(1, std::to_string(kVersion));
    if (update.step() != SQLITE_DONE) return failed(storeError(path, sqlite3_errmsg(db)));
    if (auto s = execute(db, "COMMIT;", path); !s) return failed(s.error());
    version = kVersion;
    return Ok{};
  }

  // A version 2 store gets the world-change count (0: a version 2 learner never counted), a
  // version 2 or 3 store the categories' joints (none: the paper's fit test, which their
  // learners used), one of version 4 or before the volatility evidence (0: its learner did not
  // weigh it), one of version 5 or before the lapse counts and the experiences' confirmations
  // and doubts (0: its learner believed every reward), one of version 6 or before the steps at
  // which each category was first and last seen (0: unknown; a learner that decays counts
  // them as seen when it is restored), one of version 7 or before the reward estimates (0:
  // none counted; the sign stands for itself), one of version 8 or before the tasks (its one
  // task becomes kFirstTask), one of version 9 the category last surprised (none: its learner
  // heard every surprise), in one transaction.
  Status migrate(int from_version) {
    if (auto s = execute(db, "BEGIN IMMEDIATE;", path); !s) return s;
    auto failed = [&](const Error& error) {
      detail::rollback(db);
      return Error{error.code, error.message + " (migrating the store to version " +
                                   std::to_string(kVersion) + "; the file was left unchanged)"};
    };
    std::string sql;
    if (from_version < 3)
      sql += "ALTER TABLE learner ADD COLUMN world_changes INTEGER NOT NULL DEFAULT 0;";
    if (from_version < 4)
      sql += "ALTER TABLE categories ADD COLUMN joints TEXT NOT NULL DEFAULT '[]';";
    if (from_version < 5)
      sql += "ALTER TABLE learner ADD COLUMN volatility_evidence REAL NOT NULL DEFAULT 0;";
    if (from_version < 6) {
      sql +=
          "ALTER TABLE learner ADD COLUMN rewards_heard INTEGER NOT NULL DEFAULT 0;"
          "ALTER TABLE learner ADD COLUMN lapses_seen INTEGER NOT NULL DEFAULT 0;"
          "ALTER TABLE experiences ADD COLUMN confirmations INTEGER NOT NULL DEFAULT 0;"
          "ALTER TABLE experiences ADD COLUMN doubted INTEGER NOT NULL DEFAULT 0;";
    }
    if (from_version < 7) {
      sql +=
          "ALTER TABLE categories ADD COLUMN first_seen INTEGER NOT NULL DEFAULT 0;"
          "ALTER TABLE categories ADD COLUMN last_seen INTEGER NOT NULL DEFAULT 0;";
    }
    if (from_version < 8) {
      sql +=
          "ALTER TABLE experiences ADD COLUMN estimate REAL NOT NULL DEFAULT 0;"
          "ALTER TABLE experiences ADD COLUMN rewarded INTEGER NOT NULL DEFAULT 0;";
    }
    // Before version 9 the learner table is made anew, with every column (addTaskColumns()).
    if (from_version == 9) {
      sql += "ALTER TABLE learner ADD COLUMN last_surprised INTEGER NOT NULL DEFAULT 0;";
    }
    if (auto s = execute(db, sql.c_str(), path); !s) return failed(s.error());
    if (from_version < 9) {
      if (auto s = addTaskColumns(); !s) return failed(s.error());
    }
    Statement update(db, "UPDATE meta SET value = ? WHERE key = 'version'");
    update.bind(1, std::to_string(kVersion));
    if (update.step() != SQLITE_DONE) return failed(storeError(path, sqlite3_errmsg(db)));
    if (auto s = execute(db, "COMMIT;", path); !s) return failed(s.error());
    version = kVersion;
    return Ok{};
  }

  // Version 9's knowledge tables in place of version 8's, holding the same rows as task
  // kFirstTask; inside the caller's transaction.
  Status addTaskColumns() {
    const auto& tables = detail::knowledgeTablesBeforeTasks();
    for (const auto& [table, columns] : tables) {
      const std::string rename =
          std::string("ALTER TABLE ") + table + " RENAME TO " + table + "_before_tasks;";
      if (auto s = execute(db, rename.c_str(), path); !s) return s;
    }
    if (auto s = execute(db, detail::kKnowledgeTablesSql, path); !s) return s;
    for (const auto& [table, columns] : tables) {
      const std::string copy = std::string("INSERT INTO ") + table + " (task, " + columns +
                               ") SELECT '" + kFirstTask + "', " + columns + " FROM " + table +
                               "_before_tasks; DROP TABLE " + table + "_before_tasks;";
      if (auto s = execute(db, copy.c_str(), path); !s) return s;
    }
    if (auto s = execute(db, kEpisodesTaskSql, path); !s) return s;
    return moveTaskOutOfMeta();
  }

  // The one task's states, kept in meta before version 9, as the first row of tasks.
  Status moveTaskOutOfMeta() {
    Statement insert(db,
                     "INSERT INTO tasks (name, position, created, initial_state, base_state, "
                     "base_episode) SELECT ?, 1, "
                     "COALESCE((SELECT value FROM meta WHERE key = 'created'), ''), "
                     "(SELECT value FROM meta WHERE key = 'initial_state'), "
                     "(SELECT value FROM meta WHERE key = 'base_state'), "
                     "COALESCE((SELECT CAST(value AS INTEGER) FROM meta WHERE key = "
                     "'base_episode'), 0)");
    insert.bind(1, std::string(kFirstTask));
    if (insert.step() != SQLITE_DONE) return storeError(path, sqlite3_errmsg(db));
    return execute(db,
                   "DELETE FROM meta WHERE key IN ('initial_state', 'base_state', "
                   "'base_episode');",
                   path);
  }

  // A new task (this store's `task`) starting from `start`, after the file's others; inside
  // the caller's transaction. Its categories are written as new: `categories` must be empty.
  Status insertTask(const LearnerState& start, const std::string& created) {
    Statement insert(db,
                     "INSERT INTO tasks (name, position, created, initial_state) VALUES (?, "
                     "(SELECT COALESCE(MAX(position), 0) + 1 FROM tasks), ?, ?)");
    insert.bind(1, task);
    insert.bind(2, created);
    insert.bind(3, knowledgeToJson(start).dump());
    if (insert.step() != SQLITE_DONE) return storeError(path, sqlite3_errmsg(db));
    return writeState(start);
  }

  // Sets columns of this task's row in tasks (`key` = `value` pairs), inside a transaction.
  Status updateTaskRow(const std::vector<std::pair<std::string, std::string>>& values) {
    for (const auto& [column, value] : values) {
      Statement update(db, ("UPDATE tasks SET " + column + " = ? WHERE name = ?").c_str());
      update.bind(1, value);
      update.bind(2, task);
      if (update.step() != SQLITE_DONE) return storeError(path, sqlite3_errmsg(db));
    }
    return Ok{};
  }

  Status writable() const {
    if (read_only) return Error{ErrorCode::InvalidArgument, path + ": opened for reading only"};
    return Ok{};
  }

  // Inside a write transaction: the file still holds the state this store last wrote, so no
  // other writer's step can be lost by writing over it.
  Status unchangedByOthers() const {
    Statement stored(db, "SELECT step FROM learner WHERE task = ?");
    stored.bind(1, task);
    if (stored.step() != SQLITE_ROW ||
        stored.integer(0) != static_cast<std::int64_t>(header.step)) {
      return Error{ErrorCode::IoError,
                   path + ": changed by another writer since it was opened; open it again"};
    }
    return Ok{};
  }

  // This task's episodes where `condition` holds (an SQL condition with at most one parameter,
  // `argument`), oldest first.
  Result<std::vector<Episode>> selectEpisodes(const std::string& condition,
                                              const std::string& argument) const {
    std::vector<Episode> out;
    auto status = visitEpisodes(condition, argument, [&out](Episode&& e) -> Status {
      out.push_back(std::move(e));
      return Ok{};
    });
    if (!status) return status.error();
    return out;
  }

  // Reads the selected episodes one at a time and hands each to `visit`, which may stop the
  // reading with an error of its own.
  Status visitEpisodes(const std::string& condition,
                       const std::string& argument,
                       const std::function<Status(Episode&&)>& visit) const {
    const Impl& m = *this;
    // A version 1 file, read as it is, has no request ids, one before version 9 no tasks.
    const bool tasked = version >= 9;
    const std::string sql =
        std::string(
            "SELECT id, time, source, features, decision, performed, reward, events, "
            "correct_action, ") +
        (version < 2 ? "NULL" : "request_id") + " FROM episodes WHERE " +
        (tasked ? "task = ? AND " : "") + "(" + condition + ") ORDER BY id";
    Statement select(m.db, sql.c_str());
    if (tasked) select.bind(1, m.task);
    if (!argument.empty()) select.bind(tasked ? 2 : 1, argument);
    const ActionSet& actions = m.initial.actions;
    int rc = 0;
    while ((rc = select.step()) == SQLITE_ROW) {
      Episode e;
      e.id = select.integer(0);
      e.time = select.text(1);
      e.source = select.text(2);
      const std::string where = m.path + ": episode " + std::to_string(e.id);
      try {
        e.features = json::parse(select.text(3)).get<std::vector<double>>();
        auto decision = decisionFromJson(json::parse(select.text(4)), actions);
        if (!decision)
          return Error{ErrorCode::InvalidInput, where + ": " + decision.error().message};
        e.decision = *decision;
        auto events = eventsFromJson(json::parse(select.text(7)));
        if (!events) return Error{ErrorCode::InvalidInput, where + ": " + events.error().message};
        e.events = *events;
      } catch (const json::exception& ex) {
        return Error{ErrorCode::InvalidInput, where + ": " + ex.what()};
      }
      auto performed = actions.lookup(select.text(5));
      if (!performed)
        return Error{ErrorCode::InvalidInput, where + ": " + performed.error().message};
      e.performed = *performed;
      auto reward = parseRewardValue(select.text(6));
      if (!reward) return Error{ErrorCode::InvalidInput, where + ": " + reward.error().message};
      e.reward = *reward;
      if (!select.isNull(8)) {
        auto correct = actions.lookup(select.text(8));
        if (!correct) return Error{ErrorCode::InvalidInput, where + ": " + correct.error().message};
        e.correct_action = *correct;
      }
      if (!select.isNull(9)) e.request_id = select.text(9);
      if (auto visited = visit(std::move(e)); !visited) return visited;
    }
    if (rc != SQLITE_DONE) return storeError(m.path, sqlite3_errmsg(m.db));
    return Ok{};
  }

  // After a failed transaction: the memory goes back to what the file holds.
  void reload() {
    if (auto read = detail::readKnowledgeTables(db, task, initial, path, version)) {
      categories = std::move(read->categories);
      read->categories.clear();
      header = std::move(*read);
    }
  }

  // A learner's state: only the categories that changed. After one step (`decision` then its
  // reward) only the decision's category and those the reward's events name can have
  // changed, unless the world changed (every category forgets); otherwise every category is
  // compared with what is stored.
  Status writeStep(const Learner& learner, const Decision* decision) {
    LearnerState top = learner.stateWithoutCategories();
    if (auto s = detail::writeLearnerRow(db, task, top, false, path); !s) return s;
    const auto events = learner.lastEvents();
    const bool one_step = decision && top.step == header.step + 1 &&
                          std::none_of(events.begin(), events.end(), [](const Event& e) {
                            return e.kind == Event::Kind::WorldChanged;
                          });
    if (one_step) {
      std::vector<CategoryId> touched = {decision->category};
      for (const Event& e : events) {
        for (CategoryId id : {e.category, e.other}) {
          if (id != kNoCategory) touched.push_back(id);
        }
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      if (auto s = detail::syncTouchedCategories(db, task, top, categories, touched, learner, path);
          !s) {
        return s;
      }
    } else {
      std::vector<const Category*> now;
      for (CategoryId id : learner.categoryIds()) now.push_back(learner.findCategory(id));
      if (auto s = detail::syncCategories(db, task, top, categories, now, path); !s) return s;
    }
    header = std::move(top);
    return Ok{};
  }
};

namespace {

// `task`, unless it is empty or the file's first task (whose writer's lock is the file's own):
// read before the lock is taken, from a file whose tasks keep their names and order for good.
// A file that cannot be read so is checked, under the first task's lock, by the open; should
// two writers of one task still meet, the second's first write finds the step it did not make
// (unchangedByOthers()).
std::string otherThanFirstTask(const std::string& path, const std::string& task) {
  if (task.empty()) return {};
  sqlite3* db = nullptr;
  std::string first;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 5000);
    Statement select(db, "SELECT name FROM tasks ORDER BY position LIMIT 1");
    if (select.prepared() && select.step() == SQLITE_ROW) first = select.text(0);
  }
  sqlite3_close(db);
  return first.empty() || first == task ? std::string() : task;
}

Error noSuchTask(const std::string& path,
                 const std::string& task,
                 const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return Error{ErrorCode::InvalidArgument, path + ": holds no task '" + task +
                                               "' (its tasks: " + list + "); kb new-task adds one"};
}

// Version 1 held the current state as one JSON text.
Result<LearnerState> readVersion1(sqlite3* db, const std::string& path) {
  Statement state(db, "SELECT step, state FROM knowledge WHERE id = 1");
  if (!state.prepared() || state.step() != SQLITE_ROW) {
    return Error{ErrorCode::InvalidInput, path + ": damaged: no knowledge"};
  }
  const std::int64_t step = state.integer(0);
  auto current = parseKnowledge(state.text(1), path);
  if (!current) return current.error();
  if (static_cast<std::int64_t>(current->step) != step) {
    return Error{ErrorCode::InvalidInput, path + ": damaged: the step counters disagree"};
  }
  return current;
}

}  // namespace

KnowledgeStore::KnowledgeStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KnowledgeStore::KnowledgeStore(KnowledgeStore&&) noexcept = default;
KnowledgeStore& KnowledgeStore::operator=(KnowledgeStore&&) noexcept = default;
KnowledgeStore::~KnowledgeStore() = default;

Result<KnowledgeStore> KnowledgeStore::create(const std::string& path,
                                              const LearnerState& initial,
                                              const std::string& task) {
  if (auto s = checkTaskName(path, task); !s) return s.error();
  if (std::filesystem::is_directory(path))
    return storeError(path, "is a folder, not a knowledge file");
  if (fileExists(path)) return storeError(path, "already exists; open it instead");
  auto check = Learner::fromState(initial);
  if (!check) return check.error();
  // The store is built under a temporary name and linked into place only when complete, so a
  // crash while creating leaves either no store or a whole one.
  removeAbandonedBuilds(path);
  const std::string building = buildingName(path);
  for (const char* suffix : {"", "-wal", "-shm"}) ::unlink((building + suffix).c_str());
  {
    Impl impl;
    impl.path = building;
    impl.task = task;
    if (sqlite3_open_v2(building.c_str(), &impl.db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                        nullptr) != SQLITE_OK) {
      return storeError(path, std::string("cannot create: ") + sqlite3_errmsg(impl.db));
    }
    if (auto s = impl.configure(); !s) return s.error();
    if (auto s = execute(impl.db, "BEGIN IMMEDIATE;", path); !s) return s.error();
    if (auto s = createTables(impl.db, path); !s) return s.error();
    const Provenance provenance = makeProvenance(kStoreFormat, kVersion);
    const std::string created = utcNow();
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"format", kStoreFormat},
                                     {"version", std::to_string(kVersion)},
                                     {"created", created},
                                     {"created_by", "hybridcat " + provenance.hybridcat},
                                     {"created_on", provenance.host}}) {
      Statement insert(impl.db, "INSERT INTO meta (key, value) VALUES (?, ?)");
      insert.bind(1, key);
      insert.bind(2, value);
      if (insert.step() != SQLITE_DONE) return storeError(path, sqlite3_errmsg(impl.db));
    }
    if (auto s = impl.insertTask(initial, created); !s) return s.error();
    if (auto s = execute(impl.db, "COMMIT;", path); !s) return s.error();
    // Closing the last connection checkpoints the log into the file and removes it.
  }
  // link() refuses to replace a file that appeared meanwhile.
  if (::link(building.c_str(), path.c_str()) != 0) {
    ::unlink(building.c_str());
    return storeError(path, "cannot create (it may have appeared meanwhile)");
  }
  ::unlink(building.c_str());
  return open(path, StoreAccess::ReadWrite, {}, task);
}

Result<KnowledgeStore> KnowledgeStore::open(const std::string& path,
                                            StoreAccess access,
                                            std::chrono::milliseconds wait,
                                            const std::string& task) {
  // A read-only connection cannot remove the log files SQLite makes beside a file in WAL mode;
  // those of a refused file go once its connection is closed, if this open made them and they
  // hold nothing.
  const bool had_log_files = fileExists(path + "-wal") || fileExists(path + "-shm");
  auto opened = openChecked(path, access, wait, task);
  std::error_code error;
  if (!opened && !had_log_files && std::filesystem::file_size(path + "-wal", error) == 0 &&
      !error) {
    std::filesystem::remove(path + "-wal", error);
    std::filesystem::remove(path + "-shm", error);
  }
  return opened;
}

Result<KnowledgeStore> KnowledgeStore::openChecked(const std::string& path,
                                                   StoreAccess access,
                                                   std::chrono::milliseconds wait,
                                                   const std::string& task) {
  if (!fileExists(path)) return storeError(path, "no such file");
  if (std::filesystem::is_directory(path))
    return storeError(path, "is a folder, not a knowledge file");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->read_only = access == StoreAccess::ReadOnly;
  const bool writable_folder = folderWritable(path);
  if (!impl->read_only) {
    if (!writable_folder) {
      return storeError(path, std::string("its folder cannot be written (") + std::strerror(errno) +
                                  "), so nothing can be learnt into it; it can still be read "
                                  "(kb show, history, graph, export, replay)");
    }
    // Each task has its writer: two sessions on two tasks of one file learn side by side, as
    // each writes only its task's rows, one transaction at a time.
    auto lock = detail::WriterLock::acquire(path, wait, otherThanFirstTask(path, task));
    if (!lock) return lock.error();
    impl->lock.emplace(std::move(*lock));
  }
  // Everything is checked through a read-only connection first, so a refused file is never
  // written to. In a folder that takes no files, SQLite could not make the shared-memory file a
  // reader of a WAL-mode file needs: the file is read as immutable, which nothing can change
  // there, unless a writer that stopped short left steps in its log that only a writable
  // folder can bring in.
  std::string name = path;
  int flags = SQLITE_OPEN_READONLY;
  if (!writable_folder) {
    std::error_code ec;
    if (std::filesystem::file_size(path + "-wal", ec) > 0 && !ec) {
      return storeError(path, "its last steps are still in " + path +
                                  "-wal, which a folder that cannot be written cannot bring in; "
                                  "copy the folder somewhere writable and open it there");
    }
    name = immutableUri(path);
    flags |= SQLITE_OPEN_URI;
  }
  if (sqlite3_open_v2(name.c_str(), &impl->db, flags, nullptr) != SQLITE_OK) {
    return storeError(path, std::string("cannot open: ") + sqlite3_errmsg(impl->db));
  }
  // A writer's transaction (another task's, or a checkpoint) is waited for, not read as damage.
  sqlite3_busy_timeout(impl->db, 5000);
  auto refuse = [&](const std::string& why) {
    return Error{ErrorCode::InvalidInput, path + ": " + why + "; the file was left unchanged"};
  };
  {
    Statement check(impl->db, "PRAGMA quick_check");
    if (!check.prepared() || check.step() != SQLITE_ROW || check.text(0) != "ok") {
      return refuse("not a hybridcat store or damaged (" + std::string(sqlite3_errmsg(impl->db)) +
                    ")");
    }
  }
  std::string format, version, initial_text, base_text, base_episode = "0";
  {
    Statement meta(impl->db, "SELECT key, value FROM meta");
    if (!meta.prepared()) return refuse("not a hybridcat store (no meta table)");
    int rc = 0;
    while ((rc = meta.step()) == SQLITE_ROW) {
      const std::string key = meta.text(0);
      if (key == "format") format = meta.text(1);
      if (key == "version") version = meta.text(1);
      if (key == "initial_state") initial_text = meta.text(1);
      if (key == "base_state") base_text = meta.text(1);
      if (key == "base_episode") base_episode = meta.text(1);
    }
    if (rc != SQLITE_DONE) return refuse(std::string("damaged: ") + sqlite3_errmsg(impl->db));
  }
  if (format != kStoreFormat) return refuse("not a hybridcat store (format '" + format + "')");
  int file_version = 0;
  try {
    file_version = std::stoi(version);
  } catch (const std::exception&) {
    return refuse("damaged: version '" + version + "'");
  }
  if (file_version > kVersion) {
    return Error{ErrorCode::Unsupported, path + ": store version " + version +
                                             " is newer than this hybridcat reads (" +
                                             std::to_string(kVersion) +
                                             "); upgrade hybridcat. The file was left unchanged"};
  }
  {
    // The episode log is what replay, history and exactly-once steps stand on; a store that
    // lost it is damaged even where the knowledge tables read.
    Statement episodes(impl->db,
                       "SELECT id, time, source, features, decision, performed, reward, events, "
                       "correct_action FROM episodes LIMIT 0");
    if (!episodes.prepared()) {
      return refuse(std::string("damaged: no episode log (") + sqlite3_errmsg(impl->db) + ")");
    }
  }
  if (file_version >= 9) {
    // The task asked for, or the first; its states are in its row of tasks.
    Statement select(impl->db,
                     "SELECT name, initial_state, base_state, base_episode FROM tasks ORDER BY "
                     "position");
    if (!select.prepared()) return refuse("damaged: no tasks table");
    std::vector<std::string> names;
    bool found = false;
    int rc = 0;
    while ((rc = select.step()) == SQLITE_ROW) {
      names.push_back(select.text(0));
      if (found || (!task.empty() && names.back() != task)) continue;
      found = true;
      impl->task = names.back();
      initial_text = select.text(1);
      base_text = select.isNull(2) ? "" : select.text(2);
      base_episode = std::to_string(select.integer(3));
    }
    // A list cut short is not read as the file's tasks.
    if (rc != SQLITE_DONE) {
      return storeError(path, std::string("cannot read its tasks: ") + sqlite3_errmsg(impl->db));
    }
    if (names.empty()) return refuse("damaged: it holds no task");
    if (!found) return noSuchTask(path, task, names);
  } else if (!task.empty() && task != kFirstTask) {
    return noSuchTask(path, task, {kFirstTask});
  }
  auto initial = parseKnowledge(initial_text, path + " (initial state)");
  if (!initial) return refuse(initial.error().message);
  auto base = base_text.empty() ? initial : parseKnowledge(base_text, path + " (imported state)");
  if (!base) return refuse(base.error().message);
  try {
    impl->base_episode = std::stoll(base_episode);
  } catch (const std::exception&) {
    return refuse("damaged: base episode '" + base_episode + "'");
  }
  Result<LearnerState> current =
      file_version == 1
          ? readVersion1(impl->db, path)
          : detail::readKnowledgeTables(impl->db, impl->task, *initial, path, file_version);
  if (!current) return refuse(current.error().message);
  if (auto learner = Learner::fromState(*current); !learner) {
    return refuse(learner.error().message);
  }
  impl->initial = std::move(*initial);
  impl->base = std::move(*base);
  impl->version = file_version;
  if (impl->read_only) {
    impl->categories = std::move(current->categories);
    current->categories.clear();
    impl->header = std::move(*current);
    return KnowledgeStore(std::move(impl));
  }
  sqlite3_close(impl->db);
  impl->db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &impl->db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    return storeError(path, std::string("cannot open for writing: ") + sqlite3_errmsg(impl->db));
  }
  if (auto s = impl->configure(); !s) return s.error();
  if (file_version == 1) {
    if (auto s = impl->migrateFromVersion1(*current); !s) return s.error();
  } else {
    if (file_version < kVersion) {
      if (auto s = impl->migrate(file_version); !s) return s.error();
    }
    impl->categories = std::move(current->categories);
    current->categories.clear();
    impl->header = std::move(*current);
  }
  return KnowledgeStore(std::move(impl));
}

const std::string& KnowledgeStore::path() const { return impl_->path; }
const std::string& KnowledgeStore::task() const { return impl_->task; }
const LearnerState& KnowledgeStore::initialState() const { return impl_->initial; }
const LearnerState& KnowledgeStore::baseState() const { return impl_->base; }
std::int64_t KnowledgeStore::baseEpisode() const { return impl_->base_episode; }
LearnerState KnowledgeStore::currentState() const { return impl_->current(); }
Result<Learner> KnowledgeStore::learner() const { return Learner::fromState(impl_->current()); }

Status KnowledgeStore::recordStep(const Learner& after, Episode& episode) {
  Impl& m = *impl_;
  if (auto s = m.writable(); !s) return s;
  const ActionSet& actions = m.initial.actions;
  if (auto s = execute(m.db, "BEGIN IMMEDIATE;", m.path); !s) return s;
  if (auto s = m.unchangedByOthers(); !s) {
    detail::rollback(m.db);
    return s;
  }
  auto rollback = [&](const std::string& what) {
    detail::rollback(m.db);
    m.reload();
    return storeError(m.path, what);
  };
  if (auto s = m.writeStep(after, &episode.decision); !s) return rollback(s.error().message);
  if (episode.time.empty()) episode.time = utcNow();
  Statement insert(
      m.db,
      "INSERT INTO episodes (time, source, features, decision, performed, reward, "
      "events, correct_action, request_id, task) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, episode.time);
  insert.bind(2, episode.source);
  insert.bind(3, json(episode.features).dump());
  insert.bind(4, decisionToJson(episode.decision, actions).dump());
  insert.bind(5, actions.name(episode.performed));
  insert.bind(6, formatRewardValue(episode.reward));
  insert.bind(7, eventsToJson(episode.events).dump());
  if (episode.correct_action) {
    insert.bind(8, actions.name(*episode.correct_action));
  } else {
    insert.bindNull(8);
  }
  if (episode.request_id.empty()) {
    insert.bindNull(9);
  } else {
    insert.bind(9, episode.request_id);
  }
  insert.bind(10, m.task);
  if (insert.step() != SQLITE_DONE) return rollback(sqlite3_errmsg(m.db));
  episode.id = sqlite3_last_insert_rowid(m.db);
  if (auto s = execute(m.db, "COMMIT;", m.path); !s) return rollback(s.error().message);
  return Ok{};
}

Result<std::vector<Episode>> KnowledgeStore::episodes() const {
  return impl_->selectEpisodes("1", {});
}

Status KnowledgeStore::forEachEpisode(std::int64_t after,
                                      const std::function<Status(const Episode&)>& visit) const {
  return impl_->visitEpisodes("id > " + std::to_string(after), {},
                              [&visit](Episode&& e) { return visit(e); });
}

Result<std::optional<Episode>> KnowledgeStore::episodeForRequest(
    const std::string& request_id) const {
  if (impl_->version < 2) return std::optional<Episode>();
  auto found = impl_->selectEpisodes("request_id = ?", request_id);
  if (!found) return found.error();
  if (found->empty()) return std::optional<Episode>();
  return std::optional<Episode>(std::move(found->front()));
}

std::int64_t KnowledgeStore::episodeCount() const {
  if (impl_->version < 9) {
    Statement count(impl_->db, "SELECT COUNT(*) FROM episodes");
    return count.step() == SQLITE_ROW ? count.integer(0) : 0;
  }
  Statement count(impl_->db, "SELECT COUNT(*) FROM episodes WHERE task = ?");
  count.bind(1, impl_->task);
  return count.step() == SQLITE_ROW ? count.integer(0) : 0;
}

Result<Learner> KnowledgeStore::undoLast() {
  Impl& m = *impl_;
  if (auto s = m.writable(); !s) return s.error();
  auto all = episodes();
  if (!all) return all.error();
  std::vector<Episode> kept;
  for (const Episode& e : *all) {
    if (e.id > m.base_episode) kept.push_back(e);
  }
  if (kept.empty()) {
    return Error{
        ErrorCode::InvalidInput,
        m.path + (m.base_episode > 0 ? ": nothing to undo since the import" : ": nothing to undo")};
  }
  kept.pop_back();
  auto learner = Learner::fromState(m.base);
  if (!learner) return learner.error();
  if (auto replay = replayEpisodes(*learner, kept); !replay) return replay.error();
  if (auto s = execute(m.db, "BEGIN IMMEDIATE;", m.path); !s) return s.error();
  if (auto s = m.unchangedByOthers(); !s) {
    detail::rollback(m.db);
    return s.error();
  }
  Statement remove(m.db, "DELETE FROM episodes WHERE id = ?");
  remove.bind(1, all->back().id);
  if (remove.step() != SQLITE_DONE || !m.writeStep(*learner, nullptr) ||
      !execute(m.db, "COMMIT;", m.path)) {
    const std::string why = sqlite3_errmsg(m.db);
    detail::rollback(m.db);
    m.reload();
    return storeError(m.path, why);
  }
  return learner;
}

Status KnowledgeStore::replaceState(const LearnerState& state) {
  Impl& m = *impl_;
  if (auto s = m.writable(); !s) return s;
  if (auto learner = Learner::fromState(state); !learner) return learner.error();
  if (state.schema != m.initial.schema || state.actions != m.initial.actions) {
    return Error{ErrorCode::InvalidInput,
                 m.path + ": the imported knowledge has other features or actions than the store"};
  }
  const std::int64_t base_episode = episodeCount() == 0 ? 0 : [&] {
    Statement last(m.db, "SELECT MAX(id) FROM episodes WHERE task = ?");
    last.bind(1, m.task);
    return last.step() == SQLITE_ROW ? last.integer(0) : std::int64_t{0};
  }();
  if (auto s = execute(m.db, "BEGIN IMMEDIATE;", m.path); !s) return s;
  if (auto s = m.unchangedByOthers(); !s) {
    detail::rollback(m.db);
    return s;
  }
  if (auto s = m.updateTaskRow({{"base_state", knowledgeToJson(state).dump()},
                                {"base_episode", std::to_string(base_episode)}});
      !s) {
    detail::rollback(m.db);
    return s;
  }
  if (auto s = m.writeState(state); !s) {
    detail::rollback(m.db);
    m.reload();
    return s;
  }
  if (auto s = execute(m.db, "COMMIT;", m.path); !s) {
    detail::rollback(m.db);
    m.reload();
    return s;
  }
  m.base = state;
  m.base_episode = base_episode;
  return Ok{};
}

Status KnowledgeStore::widenSchema(const Schema& wider) {
  Impl& m = *impl_;
  if (auto s = m.writable(); !s) return s;
  const Schema& narrow = m.initial.schema;
  if (wider == narrow) return Ok{};
  auto positions = narrow.positionsIn(wider);
  if (!positions) return Error{positions.error().code, m.path + ": " + positions.error().message};
  auto initial = widenState(m.initial, wider);
  auto base = widenState(m.base, wider);
  auto current = widenState(m.current(), wider);
  if (!initial || !base || !current) return storeError(m.path, "cannot widen its states");
  auto widen = [&](const std::vector<double>& values) {
    return widenValues(values, *positions, wider.valueCount());
  };
  // What the learner learnt must not change: the widened log, replayed from the widened
  // base, has to arrive at the widened current state.
  auto replayed = Learner::fromState(*base);
  if (!replayed) return replayed.error();
  if (auto s = forEachEpisode(m.base_episode,
                              [&](const Episode& e) -> Status {
                                Episode wide = e;
                                wide.features = widen(e.features);
                                if (auto d = replayEpisode(*replayed, wide); !d) return d.error();
                                return Ok{};
                              });
      !s) {
    return s;
  }
  if (replayed->state() != *current) {
    return Error{ErrorCode::InvalidInput,
                 m.path + ": widening it to " + wider.describe() +
                     " would change what its log teaches; the file was left unchanged"};
  }
  if (auto s = execute(m.db, "BEGIN IMMEDIATE;", m.path); !s) return s;
  auto failed = [&](const std::string& why) -> Status {
    detail::rollback(m.db);
    m.reload();
    return storeError(m.path, why + " (widening its schema; the file was left unchanged)");
  };
  if (auto s = m.unchangedByOthers(); !s) {
    detail::rollback(m.db);
    return s;
  }
  std::vector<std::pair<std::string, std::string>> states{
      {"initial_state", knowledgeToJson(*initial).dump()}};
  if (m.base_episode > 0 || m.base != m.initial)
    states.emplace_back("base_state", knowledgeToJson(*base).dump());
  if (auto s = m.updateTaskRow(states); !s) return failed(s.error().message);
  {
    // Every logged object, rewritten in place; read first, as SQLite may not step a select
    // over rows that are being updated.
    std::vector<std::pair<std::int64_t, std::string>> rows;
    Statement select(m.db, "SELECT id, features FROM episodes WHERE task = ? ORDER BY id");
    select.bind(1, m.task);
    int rc = 0;
    while ((rc = select.step()) == SQLITE_ROW) {
      std::vector<double> values;
      try {
        values = json::parse(select.text(1)).get<std::vector<double>>();
      } catch (const json::exception& ex) {
        return failed("episode " + std::to_string(select.integer(0)) + ": " + ex.what());
      }
      rows.emplace_back(select.integer(0), json(widen(values)).dump());
    }
    if (rc != SQLITE_DONE) return failed(sqlite3_errmsg(m.db));
    Statement update(m.db, "UPDATE episodes SET features = ? WHERE id = ?");
    for (const auto& [id, features] : rows) {
      update.bind(1, features);
      update.bind(2, id);
      if (update.step() != SQLITE_DONE) return failed(sqlite3_errmsg(m.db));
      update.reset();
    }
  }
  const Schema previous = m.initial.schema;
  m.initial.schema = wider;  // the tables are read and written over the initial schema
  if (auto s = m.writeState(*current); !s) {
    m.initial.schema = previous;
    return failed(s.error().message);
  }
  if (auto s = execute(m.db, "COMMIT;", m.path); !s) {
    m.initial.schema = previous;
    return failed(s.error().message);
  }
  m.initial = std::move(*initial);
  m.base = std::move(*base);
  return Ok{};
}

Result<std::vector<TaskSummary>> KnowledgeStore::tasks() const {
  const Impl& m = *impl_;
  if (m.version < 9) {
    return std::vector<TaskSummary>{
        {m.task, m.initial.actions.names(), episodeCount(), m.categories.size(), m.header.step}};
  }
  Statement select(m.db,
                   "SELECT t.name, t.initial_state, "
                   "(SELECT COUNT(*) FROM episodes e WHERE e.task = t.name), "
                   "(SELECT COUNT(*) FROM categories c WHERE c.task = t.name), "
                   "(SELECT step FROM learner l WHERE l.task = t.name) "
                   "FROM tasks t ORDER BY t.position");
  std::vector<TaskSummary> out;
  int rc = 0;
  while ((rc = select.step()) == SQLITE_ROW) {
    TaskSummary summary;
    summary.name = select.text(0);
    auto initial = parseKnowledge(select.text(1), m.path + " (task " + summary.name + ")");
    if (!initial) return initial.error();
    summary.actions = initial->actions.names();
    summary.episodes = select.integer(2);
    summary.categories = static_cast<std::size_t>(select.integer(3));
    summary.step = static_cast<std::uint64_t>(select.integer(4));
    out.push_back(std::move(summary));
  }
  if (rc != SQLITE_DONE) return storeError(m.path, sqlite3_errmsg(m.db));
  return out;
}

Status KnowledgeStore::addTask(const std::string& name, const LearnerState& initial) {
  Impl& m = *impl_;
  if (auto s = m.writable(); !s) return s;
  if (auto s = checkTaskName(m.path, name); !s) return s;
  if (auto learner = Learner::fromState(initial); !learner) return learner.error();
  auto existing = tasks();
  if (!existing) return existing.error();
  for (const TaskSummary& t : *existing) {
    if (t.name == name) {
      return Error{ErrorCode::InvalidArgument,
                   m.path + ": already holds a task '" + name + "'; name the new one otherwise"};
    }
  }
  // The new task is written by a store of its own over the same connection, so that the
  // writing code is the one every step uses; this store's task and memory stay as they are.
  Impl adding;
  adding.db = m.db;
  // The connection is this store's: the borrower must not close it, however it ends.
  struct Borrowed {
    Impl& borrower;
    ~Borrowed() { borrower.db = nullptr; }
  } borrowed{adding};
  adding.path = m.path;
  adding.task = name;
  adding.initial = initial;
  Status status = execute(m.db, "BEGIN IMMEDIATE;", m.path);
  if (status) status = adding.insertTask(initial, utcNow());
  if (status) status = execute(m.db, "COMMIT;", m.path);
  if (!status) {
    detail::rollback(m.db);
    return status;
  }
  return Ok{};
}

Result<Decision> replayEpisode(Learner& learner, const Episode& episode) {
  auto decision = learner.perceive(episode.features);
  if (!decision) {
    return Error{decision.error().code,
                 "episode " + std::to_string(episode.id) + ": " + decision.error().message};
  }
  Decision performed = *decision;
  performed.action = episode.performed;
  if (auto summary = learner.reward(performed, episode.reward); !summary) {
    return Error{summary.error().code,
                 "episode " + std::to_string(episode.id) + ": " + summary.error().message};
  }
  return decision;
}

Result<std::vector<Decision>> replayEpisodes(Learner& learner,
                                             const std::vector<Episode>& episodes) {
  std::vector<Decision> decisions;
  for (const Episode& episode : episodes) {
    auto decision = replayEpisode(learner, episode);
    if (!decision) return decision.error();
    decisions.push_back(*decision);
  }
  return decisions;
}

}  // namespace hybridcat::io
