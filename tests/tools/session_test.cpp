// The supervisor session as a process: scripted input gives the same knowledge as the library
// fed the same inputs, and killing it at any moment leaves a consistent store that holds every
// acknowledged episode.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "cli_process.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/io/stream_csv.h"
#include "hybridcat/knowledge/learner.h"

namespace {

using namespace hybridcat;
namespace fs = std::filesystem;

using hybridcat::test_support::runShell;

fs::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_session_test_", name);
}

TEST(Session, ScriptGivesTheSameKnowledgeAsTheLibrary) {
  const auto dir = scratch("script");
  // Objects and rewards alternate on stdin; rewards are words, symbols and action names.
  Rng rng(12);
  std::ofstream script(dir / "script.txt");
  std::vector<std::vector<double>> objects;
  std::vector<std::string> rewards;
  const char* words[] = {"+", "-", "0", "good", "bad", "fruit-basket", "toy-box"};
  for (int i = 0; i < 60; ++i) {
    const auto type = static_cast<eval::sorting::SortingType>(rng.uniformIndex(6));
    objects.push_back(eval::sorting::uncertainFeatures(type, rng));
    rewards.emplace_back(words[rng.uniformIndex(7)]);
    for (double v : objects.back()) script << v << ' ';
    script << '\n' << rewards.back() << '\n';
    if (i == 30) script << "show\n";
  }
  script.close();
  const std::string kb = (dir / "kb.db").string();
  ASSERT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " session --kb " + kb + " --seed 5 --quiet < " +
                     (dir / "script.txt").string() + " > " + (dir / "out.txt").string()),
            0);

  auto learner = knowledge::Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                            knowledge::LearnerOptions::defaults(), 5)
                     .value();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto decision = learner.perceive(objects[i]).value();
    knowledge::Reward reward;
    if (auto parsed = knowledge::parseReward(rewards[i])) {
      reward = *parsed;
    } else {
      const auto action = learner.actions().find(rewards[i]).value();
      reward =
          decision.action == action ? knowledge::Reward::Positive : knowledge::Reward::Negative;
    }
    ASSERT_TRUE(learner.reward(decision, reward).ok());
  }
  auto store = io::KnowledgeStore::open(kb);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ(store->episodeCount(), 60);
  EXPECT_EQ(store->currentState(), learner.state());
}

TEST(Session, BadInputIsRefusedAndStoresNothing) {
  const auto dir = scratch("bad");
  const std::string kb = (dir / "kb.db").string();
  const std::string cli = std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb;
  EXPECT_EQ(runShell("printf '1 0 0 0 1 0\\n+\\n' | " + cli + " > /dev/null"), 0);
  EXPECT_EQ(runShell("printf '1 0 0 0 1\\n+\\n' | " + cli + " > /dev/null 2>&1"), 3);
  EXPECT_EQ(runShell("printf '1 0 nan 0 1 0\\n+\\n' | " + cli + " > /dev/null 2>&1"), 3);
  EXPECT_EQ(runShell("printf '1 0 0 0 1 0\\nmaybe\\n' | " + cli + " > /dev/null 2>&1"), 3);
  EXPECT_EQ(runShell("printf '1 0 0 0 1 0\\n' | " + cli + " > /dev/null 2>&1"), 3);
  EXPECT_EQ(io::KnowledgeStore::open(kb)->episodeCount(), 1);
  // A damaged store is refused, not overwritten.
  const std::string bad = (dir / "damaged.db").string();
  std::ofstream(bad) << "this is not a database at all, but somebody's notes";
  EXPECT_EQ(runShell("printf '1 0 0 0 1 0\\n+\\n' | " + std::string(HYBRIDCAT_CLI) +
                     " session --quiet --kb " + bad + " > /dev/null 2>&1"),
            3);
  std::ifstream in(bad);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "this is not a database at all, but somebody's notes");
}

// Kills a session streaming many objects at random moments; each time the store must open,
// be consistent (its step counter equals its episodes, its state is what replaying the log
// gives) and hold at least every episode the session acknowledged on stdout.
TEST(Session, CrashSafetyUnderKill9) {
  const auto dir = scratch("crash");
  Rng rng(99);
  eval::sorting::SortingScenarioOptions scenario;
  scenario.objects = 3000;
  scenario.variant = eval::sorting::SortingVariant::Uncertain;
  Rng objects_rng(1);
  const auto stream = eval::sorting::makeSortingMultiset(scenario, objects_rng).value();
  const auto csv = (dir / "objects.csv").string();
  {
    std::ofstream out(csv);
    io::writeStreamCsv(out, eval::sorting::shuffled(stream, rng));
  }
  // Runs whose kill landed while steps were being stored: the test has checked nothing unless
  // some did.
  std::size_t checked = 0;
  for (int run = 0; run < 12; ++run) {
    const auto kb = (dir / ("kb" + std::to_string(run) + ".db")).string();
    const auto out = (dir / ("out" + std::to_string(run) + ".txt")).string();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      FILE* f = std::freopen(out.c_str(), "w", stdout);
      (void)f;
      execl(HYBRIDCAT_CLI, HYBRIDCAT_CLI, "session", "--quiet", "--kb", kb.c_str(), "--stream",
            csv.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    // Kill while steps are being stored, however fast this build is (the sanitizers slow the
    // start by far more than a fixed delay allows): wait for the first acknowledged episode,
    // then a random moment more.
    for (int waited = 0; waited < 6000; ++waited) {
      std::ifstream printed(out);
      std::string first;
      if (std::getline(printed, first) && first.rfind("stored episode", 0) == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(rng.uniformIndex(200)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!fs::exists(kb)) continue;  // killed before the store was created
    auto store = io::KnowledgeStore::open(kb);
    ASSERT_TRUE(store.ok()) << "run " << run << ": " << store.error().message;
    const auto episodes = store->episodes().value();
    EXPECT_EQ(static_cast<std::int64_t>(store->currentState().step), store->episodeCount());
    auto replayed = knowledge::Learner::fromState(store->initialState()).value();
    ASSERT_TRUE(io::replayEpisodes(replayed, episodes).ok());
    EXPECT_EQ(replayed.state(), store->currentState()) << "run " << run;
    std::ifstream printed(out);
    std::string line;
    std::int64_t acknowledged = 0;
    while (std::getline(printed, line)) acknowledged += line.rfind("stored episode", 0) == 0;
    EXPECT_GE(store->episodeCount(), acknowledged) << "run " << run;
    if (WIFSIGNALED(status) && store->episodeCount() > 0) ++checked;
  }
  EXPECT_GT(checked, 0u) << "no kill landed while the session was storing steps";
}

// A stream session stopped at random moments and started again with the same command, each
// time: killed (SIGKILL) it may have stored a step it had not yet acknowledged; interrupted
// (SIGINT, SIGTERM) it finishes the step under way, so what it printed is what it stored, and
// exits with 128 + the signal. Either way it goes on after the last row it stored, so the store
// ends with every row once, in order, and the knowledge of a run that was never stopped.
TEST(Session, ARestartedStreamSessionStoresEveryRowOnce) {
  const auto dir = scratch("resume");
  Rng rng(5);
  eval::sorting::SortingScenarioOptions scenario;
  scenario.objects = 3000;
  scenario.variant = eval::sorting::SortingVariant::Uncertain;
  Rng objects_rng(3);
  const auto objects = eval::sorting::makeSortingMultiset(scenario, objects_rng).value();
  const auto csv = (dir / "objects.csv").string();
  {
    std::ofstream out(csv);
    io::writeStreamCsv(out, eval::sorting::shuffled(objects, rng));
  }
  const auto whole = (dir / "whole.db").string();
  ASSERT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + whole + " --stream " +
                     csv + " > /dev/null"),
            0);
  const auto kb = (dir / "stopped.db").string();
  const auto out = (dir / "out.txt").string();
  const auto acknowledgedLines = [&out] {
    std::ifstream printed(out);
    std::string line;
    std::int64_t count = 0;
    while (std::getline(printed, line)) count += line.rfind("stored episode", 0) == 0;
    return count;
  };
  const auto storedEpisodes = [&kb]() -> std::int64_t {
    if (!fs::exists(kb)) return 0;
    return io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value().episodeCount();
  };
  // 100 kill -9s, 100 SIGINTs and 10 SIGTERMs, in turn; then one run to the end.
  std::map<int, int> stopped_by;
  for (int run = 0; run <= 210; ++run) {
    const int signal = run == 210 ? 0 : run % 21 == 20 ? SIGTERM : run % 2 == 0 ? SIGKILL : SIGINT;
    const std::int64_t before = storedEpisodes();
    std::ofstream(out, std::ios::trunc).close();  // no line of the run before counts
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      FILE* f = std::freopen(out.c_str(), "w", stdout);
      (void)f;
      execl(HYBRIDCAT_CLI, HYBRIDCAT_CLI, "session", "--quiet", "--kb", kb.c_str(), "--stream",
            csv.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    if (signal != 0) {
      // After a random number of acknowledged steps, however fast this build is.
      const std::int64_t steps = 1 + static_cast<std::int64_t>(rng.uniformIndex(10));
      for (int waited = 0; waited < 20000 && acknowledgedLines() < steps; ++waited) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      kill(pid, signal);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    const std::int64_t gained = storedEpisodes() - before;
    if (signal == SIGKILL) {
      ASSERT_TRUE(WIFSIGNALED(status)) << "run " << run;
      EXPECT_GE(gained, acknowledgedLines()) << "run " << run;
    } else if (signal != 0) {
      ASSERT_TRUE(WIFEXITED(status)) << "run " << run;
      EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << "run " << run;
      EXPECT_EQ(gained, acknowledgedLines()) << "run " << run;
    } else {
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 0);
    }
    ++stopped_by[signal];
  }
  EXPECT_EQ(stopped_by[SIGKILL], 100);
  EXPECT_EQ(stopped_by[SIGINT], 100);
  auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value();
  const auto episodes = store.episodes().value();
  ASSERT_EQ(episodes.size(), objects.items.size());
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_EQ(episodes[i].request_id.substr(episodes[i].request_id.rfind(':') + 1),
              std::to_string(i + 1));
  }
  EXPECT_EQ(store.currentState(),
            io::KnowledgeStore::open(whole, io::StoreAccess::ReadOnly).value().currentState());
}

// Two sessions on one file, started together 40 times, on a new file and on one that holds part
// of the stream: whichever comes second is refused at once, naming the first (or, if the first
// has already finished, goes on after its last row), and the file ends with every row once, in
// order, and the state of one session run alone.
TEST(Session, TwoSessionsStartedTogetherNeverLoseOrRepeatAStep) {
  const auto dir = scratch("race");
  eval::sorting::SortingScenarioOptions scenario;
  scenario.objects = 30;
  scenario.variant = eval::sorting::SortingVariant::Uncertain;
  Rng objects_rng(8);
  const auto objects = eval::sorting::makeSortingMultiset(scenario, objects_rng).value();
  const auto csv = (dir / "objects.csv").string();
  {
    std::ofstream out(csv);
    io::writeStreamCsv(out, objects);
  }
  const auto alone = (dir / "alone.db").string();
  ASSERT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + alone + " --stream " +
                     csv + " > /dev/null"),
            0);
  const auto expected = io::KnowledgeStore::open(alone, io::StoreAccess::ReadOnly).value();

  struct Started {
    pid_t pid;
    std::string err;
  };
  const auto start = [&](const std::string& kb, const std::string& err) {
    const pid_t pid = fork();
    if (pid == 0) {
      FILE* out = std::freopen("/dev/null", "w", stdout);
      FILE* errors = std::freopen(err.c_str(), "w", stderr);
      (void)out;
      (void)errors;
      execl(HYBRIDCAT_CLI, HYBRIDCAT_CLI, "session", "--quiet", "--kb", kb.c_str(), "--stream",
            csv.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return Started{pid, err};
  };
  int refused = 0;
  for (int round = 0; round < 40; ++round) {
    const auto kb = (dir / ("race" + std::to_string(round) + ".db")).string();
    if (round % 2 == 1) {  // a file that holds the first half of the stream already
      ASSERT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " session --quiet --max-objects 15 --kb " +
                         kb + " --stream " + csv + " > /dev/null"),
                0);
    }
    std::array<Started, 2> sessions{start(kb, (dir / "a.err").string()),
                                    start(kb, (dir / "b.err").string())};
    std::array<int, 2> codes{};
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_GT(sessions[i].pid, 0);
      int status = 0;
      ASSERT_EQ(waitpid(sessions[i].pid, &status, 0), sessions[i].pid);
      ASSERT_TRUE(WIFEXITED(status)) << "round " << round;
      codes[i] = WEXITSTATUS(status);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t other = 1 - i;
      if (codes[i] == 0) continue;
      ++refused;
      std::ifstream in(sessions[i].err);
      const std::string err((std::istreambuf_iterator<char>(in)), {});
      EXPECT_EQ(codes[i], 4) << "round " << round << ": " << err;
      EXPECT_EQ(codes[other], 0) << "round " << round;
      EXPECT_NE(err.find("in use by process " + std::to_string(sessions[other].pid)),
                std::string::npos)
          << "round " << round << ": " << err;
    }
    auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value();
    const auto episodes = store.episodes().value();
    ASSERT_EQ(episodes.size(), objects.items.size()) << "round " << round;
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      EXPECT_EQ(episodes[i].request_id.substr(episodes[i].request_id.rfind(':') + 1),
                std::to_string(i + 1))
          << "round " << round;
    }
    EXPECT_EQ(store.currentState(), expected.currentState()) << "round " << round;
  }
  // Started together, the second is refused far more often than it finds the first finished.
  EXPECT_GT(refused, 0);
  fs::remove_all(dir);
}

}  // namespace
