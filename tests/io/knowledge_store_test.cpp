#include "hybridcat/io/knowledge_store.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "hybridcat/core/rng.h"
#include "hybridcat/io/knowledge_json.h"
#include "scratch_files.h"

namespace hybridcat::io {
namespace {

using namespace knowledge;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return testing::scratchDirectory("hybridcat_store_test_", name);
}

std::string contents(const fs::path& path) { return testing::fileContents(path); }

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
    episode.reward = d.action == (episode.features[4] > 0 ? 1u : 0u) ? 1.0 : -1.0;
    ASSERT_TRUE(learner.reward(d, episode.reward).ok());
    episode.events.assign(learner.lastEvents().begin(), learner.lastEvents().end());
    ASSERT_TRUE(store.recordStep(learner, episode).ok());
  }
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

TEST(KnowledgeStore, EpisodesAreReadOneAtATimeInOrderAndAVisitorMayStop) {
  const auto dir = scratch("each");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  auto store = KnowledgeStore::create(path, learner.state());
  ASSERT_TRUE(store.ok()) << store.error().message;
  Rng rng(4);
  learnAndStore(learner, *store, rng, 30);
  const auto all = store->episodes().value();
  std::vector<std::int64_t> seen;
  Learner replayed = Learner::fromState(store->initialState()).value();
  ASSERT_TRUE(store
                  ->forEachEpisode(0,
                                   [&](const Episode& e) -> Status {
                                     seen.push_back(e.id);
                                     EXPECT_EQ(e.features, all[seen.size() - 1].features);
                                     auto d = replayEpisode(replayed, e);
                                     if (!d) return d.error();
                                     EXPECT_EQ(*d, e.decision);  // the learner is deterministic
                                     return Ok{};
                                   })
                  .ok());
  ASSERT_EQ(seen.size(), 30u);
  EXPECT_EQ(seen.front(), 1);
  EXPECT_EQ(seen.back(), 30);
  EXPECT_EQ(replayed.state(), store->currentState());

  std::vector<std::int64_t> after;
  const Status stopped = store->forEachEpisode(25, [&](const Episode& e) -> Status {
    after.push_back(e.id);
    if (e.id == 27) return Error{ErrorCode::InvalidInput, "stop at 27"};
    return Ok{};
  });
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.error().message, "stop at 27");
  EXPECT_EQ(after, (std::vector<std::int64_t>{26, 27}));
}

// A view of `folder` that takes no new files, for as long as it lives: the folder itself made
// read-only where permissions bind (not for root), else a read-only bind mount of it where the
// test may mount (root in a container); `path` is empty when neither is possible here.
class ReadOnlyFolder {
 public:
  explicit ReadOnlyFolder(const fs::path& folder) : folder_(folder) {
    ::chmod(folder.c_str(), 0555);
    if (::access(folder.c_str(), W_OK) != 0) {
      path_ = folder;
      return;
    }
    ::chmod(folder.c_str(), 0755);
    const fs::path view = folder.string() + "_read_only";
    fs::create_directories(view);
    const std::string mount = "mount --bind '" + folder.string() + "' '" + view.string() +
                              "' 2>/dev/null && mount -o remount,ro,bind '" + view.string() +
                              "' 2>/dev/null";
    if (std::system(mount.c_str()) == 0 && ::access(view.c_str(), W_OK) != 0) {
      path_ = view;
      mounted_ = true;
    } else {
      std::system(("umount '" + view.string() + "' 2>/dev/null").c_str());
    }
  }
  ~ReadOnlyFolder() {
    if (mounted_) std::system(("umount '" + path_.string() + "'").c_str());
    ::chmod(folder_.c_str(), 0755);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path folder_;
  fs::path path_;
  bool mounted_ = false;
};

TEST(KnowledgeStore, AStoreInAFolderThatCannotBeWrittenIsReadButNotLearntInto) {
  const auto dir = scratch("read_only_folder");
  Learner learner = freshLearner();
  {
    auto store = KnowledgeStore::create((dir / "kb.db").string(), learner.state());
    ASSERT_TRUE(store.ok()) << store.error().message;
    Rng rng(3);
    learnAndStore(learner, *store, rng, 20);
  }
  const std::string bytes = contents(dir / "kb.db");
  ReadOnlyFolder folder(dir);
  if (folder.path().empty()) GTEST_SKIP() << "no read-only folder can be made here";
  const std::string path = (folder.path() / "kb.db").string();

  auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  EXPECT_EQ(reader->currentState(), learner.state());
  EXPECT_EQ(reader->episodes().value().size(), 20u);

  auto writer = KnowledgeStore::open(path);
  ASSERT_FALSE(writer.ok());
  EXPECT_EQ(writer.error().code, ErrorCode::IoError);
  EXPECT_NE(writer.error().message.find("its folder cannot be written"), std::string::npos)
      << writer.error().message;
  EXPECT_EQ(contents(folder.path() / "kb.db"), bytes);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder.path())) ++files;
  EXPECT_EQ(files, 1u);  // no lock, no log, no shared memory beside it
}

TEST(KnowledgeStore, StepsLeftInTheLogOfAReadOnlyFolderAreNamedNotHidden) {
  const auto dir = scratch("read_only_log");
  Learner learner = freshLearner();
  ASSERT_TRUE(KnowledgeStore::create((dir / "kb.db").string(), learner.state()).ok());
  std::ofstream(dir / "kb.db-wal") << "steps a writer committed and did not bring in";
  ReadOnlyFolder folder(dir);
  if (folder.path().empty()) GTEST_SKIP() << "no read-only folder can be made here";
  auto reader = KnowledgeStore::open((folder.path() / "kb.db").string(), StoreAccess::ReadOnly);
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.error().message.find("kb.db-wal, which a folder that cannot be written"),
            std::string::npos)
      << reader.error().message;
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
  EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->currentState(), before_last);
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
  const LearnerState base = store.baseState();
  { const KnowledgeStore closed = std::move(store); }
  auto reopened = KnowledgeStore::open(path).value();
  EXPECT_EQ(reopened.baseState(), base);
  EXPECT_EQ(reopened.undoLast()->state(), after_first);
  EXPECT_TRUE(reopened.undoLast().ok());
  auto refused = reopened.undoLast();
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("since the import"), std::string::npos);
  EXPECT_EQ(reopened.currentState(), reopened.baseState());  // back at the imported knowledge
}

TEST(KnowledgeStore, OneWriterAtATimeAndReadersBesideIt) {
  const fs::path dir = scratch("writer");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  Rng rng(4);
  {
    auto writer = KnowledgeStore::create(path, learner.state()).value();
    EXPECT_TRUE(fs::exists(path + "-writer"));
    const auto second = KnowledgeStore::open(path);
    ASSERT_FALSE(second.ok());
    EXPECT_NE(second.error().message.find("in use by process " + std::to_string(::getpid())),
              std::string::npos)
        << second.error().message;
    auto reader = KnowledgeStore::open(path, StoreAccess::ReadOnly).value();
    learnAndStore(learner, writer, rng, 3);
    EXPECT_EQ(KnowledgeStore::open(path, StoreAccess::ReadOnly)->episodeCount(), 3);
    Episode episode;
    EXPECT_FALSE(reader.recordStep(learner, episode).ok());
    EXPECT_FALSE(reader.undoLast().ok());
  }
  EXPECT_FALSE(fs::exists(path + "-writer"));
  EXPECT_TRUE(KnowledgeStore::open(path).ok());
  fs::remove_all(dir);
}

TEST(KnowledgeStore, ASecondWriterMayWaitForTheFirstToLeave) {
  const fs::path dir = scratch("wait");
  const std::string path = (dir / "kb.db").string();
  Learner learner = freshLearner();
  auto first =
      std::make_unique<KnowledgeStore>(KnowledgeStore::create(path, learner.state()).value());
  // Waiting less than the first writer stays: refused, and only after the wait.
  auto started = std::chrono::steady_clock::now();
  const auto impatient =
      KnowledgeStore::open(path, StoreAccess::ReadWrite, std::chrono::milliseconds(150));
  EXPECT_FALSE(impatient.ok());
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(150));
  // Waiting longer: it gets the file once the first lets it go.
  std::thread leaving([&first] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    first.reset();
  });
  started = std::chrono::steady_clock::now();
  auto patient = KnowledgeStore::open(path, StoreAccess::ReadWrite, std::chrono::seconds(30));
  leaving.join();
  ASSERT_TRUE(patient.ok()) << patient.error().message;
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(250));
  fs::remove_all(dir);
}

TEST(KnowledgeStore, AWriterInAnotherProcessIsNamed) {
  const fs::path dir = scratch("other_writer");
  const std::string path = (dir / "kb.db").string();
  { (void)KnowledgeStore::create(path, freshLearner().state()).value(); }
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto store = KnowledgeStore::open(path);
    const char opened = store.ok() ? 'y' : 'n';
    (void)!::write(ready[1], &opened, 1);
    char go = 0;
    (void)!::read(done[0], &go, 1);
    ::_exit(0);
  }
  char opened = 0;
  ASSERT_EQ(::read(ready[0], &opened, 1), 1);
  ASSERT_EQ(opened, 'y');
  const auto refused = KnowledgeStore::open(path);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("in use by process " + std::to_string(child)),
            std::string::npos)
      << refused.error().message;
  (void)!::write(done[1], "x", 1);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  EXPECT_TRUE(KnowledgeStore::open(path).ok());
  for (int fd : {ready[0], ready[1], done[0], done[1]}) ::close(fd);
  fs::remove_all(dir);
}

// A writer writes its process id into the lock file just after taking the lock; one refused in
// between still learns whom to stop. The child here holds the lock as a writer does and writes
// its id a moment later.
TEST(KnowledgeStore, AWriterThatHasJustTakenTheLockIsNamedToo) {
  const fs::path dir = scratch("fresh_writer");
  const std::string path = (dir / "kb.db").string();
  { (void)KnowledgeStore::create(path, freshLearner().state()).value(); }
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::open((path + "-writer").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    struct flock lock {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    const char locked = fd >= 0 && ::fcntl(fd, F_OFD_SETLK, &lock) == 0 ? 'y' : 'n';
    (void)!::write(ready[1], &locked, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string pid = std::to_string(::getpid()) + "\n";
    (void)!::write(fd, pid.data(), pid.size());
    char go = 0;
    (void)!::read(done[0], &go, 1);
    ::unlink((path + "-writer").c_str());
    ::_exit(0);
  }
  char locked = 0;
  ASSERT_EQ(::read(ready[0], &locked, 1), 1);
  ASSERT_EQ(locked, 'y');
  const auto refused =
      KnowledgeStore::open(path, StoreAccess::ReadWrite, std::chrono::milliseconds(0));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("in use by process " + std::to_string(child)),
            std::string::npos)
      << refused.error().message;
  (void)!::write(done[1], "x", 1);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  EXPECT_TRUE(KnowledgeStore::open(path).ok());
  for (int fd : {ready[0], ready[1], done[0], done[1]}) ::close(fd);
  fs::remove_all(dir);
}

// A creation builds the file under a name of its own process and links it into place; what a
// crashed creation left is removed by the next one, what a running one builds is not.
TEST(KnowledgeStore, WhatACrashedCreationLeftIsRemovedAndARunningOneIsLeftAlone) {
  const fs::path dir = scratch("abandoned");
  const std::string path = (dir / "kb.db").string();
  const pid_t gone = ::fork();
  ASSERT_GE(gone, 0);
  if (gone == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(gone, nullptr, 0), gone);
  const std::string abandoned = path + ".creating-" + std::to_string(gone);
  const std::string running = path + ".creating-" + std::to_string(::getppid());
  for (const std::string& file : {abandoned, abandoned + "-wal", running}) {
    std::ofstream(file) << "half a store";
  }
  ASSERT_TRUE(KnowledgeStore::create(path, freshLearner().state()).ok());
  EXPECT_FALSE(fs::exists(abandoned));
  EXPECT_FALSE(fs::exists(abandoned + "-wal"));
  EXPECT_TRUE(fs::exists(running));
  EXPECT_FALSE(fs::exists(path + ".creating-" + std::to_string(::getpid())));
  EXPECT_TRUE(KnowledgeStore::open(path, StoreAccess::ReadOnly).ok());
  fs::remove_all(dir);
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
    for (const auto access : {StoreAccess::ReadWrite, StoreAccess::ReadOnly}) {
      auto store = KnowledgeStore::open(path.string(), access);
      EXPECT_FALSE(store.ok()) << name;
      if (!store.ok()) {
        EXPECT_NE(store.error().message.find(path.string()), std::string::npos);
      }
      EXPECT_EQ(contents(path), data) << name << " was modified";
      // Nothing is left beside it: the log files SQLite made for the refused file are gone.
      EXPECT_FALSE(fs::exists(path.string() + "-wal")) << name;
      EXPECT_FALSE(fs::exists(path.string() + "-shm")) << name;
    }
  }
}

TEST(KnowledgeStore, AStoreWithoutItsEpisodeLogIsRefusedAsDamaged) {
  const auto dir = scratch("no_episodes");
  const std::string path = (dir / "kb.db").string();
  {
    Learner learner = freshLearner();
    auto store = KnowledgeStore::create(path, learner.state()).value();
    Rng rng(1);
    learnAndStore(learner, store, rng, 5);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DROP TABLE episodes", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const std::string bytes = contents(path);
  for (const StoreAccess access : {StoreAccess::ReadOnly, StoreAccess::ReadWrite}) {
    auto store = KnowledgeStore::open(path, access);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(store.error().message.find("damaged: no episode log"), std::string::npos)
        << store.error().message;
    EXPECT_EQ(contents(path), bytes);
  }
}

}  // namespace
}  // namespace hybridcat::io
