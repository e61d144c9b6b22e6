#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::io {

/// One logged learning step.
struct Episode {
  std::int64_t id = 0;  ///< 1, 2, ... in order
  std::string time;     ///< UTC, ISO 8601
  std::string source;   ///< where the object came from (file, "stdin", "stream:3")
  std::vector<double> features;
  knowledge::Decision decision;  ///< what the learner chose, and why
  ActionId performed = 0;        ///< the action rewarded (the chosen one unless overridden)
  /// The reward in [-1, 1] (docs/algorithm.md, D53): 1 positive, -1 negative, 0 neutral.
  double reward = 0.0;
  std::vector<knowledge::Event> events;    ///< of the reward
  std::optional<ActionId> correct_action;  ///< when the input named it
  /// The request that showed the object, when its sender named one: a second request of
  /// that name gets this episode instead of a second step (docs/api.md). Unique in a store.
  std::string request_id;
};

/// One task of a knowledge file, as tasks() lists them.
struct TaskSummary {
  std::string name;
  std::vector<std::string> actions;
  std::int64_t episodes = 0;
  std::size_t categories = 0;
  std::uint64_t step = 0;  ///< of its learner
};

/// The name of a file's first task when none is given, and of the one task of a file written
/// before files held several.
inline constexpr const char* kFirstTask = "main";

/// How a store is opened: by its one writer, or by any number of readers beside it.
enum class StoreAccess { ReadWrite, ReadOnly };

/// A learner's knowledge in an SQLite file (docs/file_formats.md): its initial state, its
/// current state and the log of every episode. A file holds one or more named tasks, each a
/// learner of its own with its own log (docs/algorithm.md, D59); a store reads and writes the
/// task it was opened on, and the others stay as they are. Each learning step is one transaction
/// with synchronous commits, so a crash or kill at any moment leaves the state before the step or
/// after it, and an episode acknowledged after recordStep() returned is never lost.
///
/// open() checks the file before touching it: a file that is not a hybridcat store, is damaged
/// or truncated, or comes from a newer version is refused with a message and left unchanged.
class KnowledgeStore {
 public:
  inline static constexpr int kVersion = 10;

  /// Creates a new store holding `initial` (a fresh learner's state) as task `task`; refuses an
  /// existing file.
  static Result<KnowledgeStore> create(const std::string& path,
                                       const knowledge::LearnerState& initial,
                                       const std::string& task = kFirstTask);
  /// Opens a store. Its writer holds the file's writer lock for as long as the store is open:
  /// a second writer is refused with the first one's process id, at once or after waiting up
  /// to `wait` for the first to let the file go. A reader takes no
  /// lock, never writes (a version 1 store is read as it is, not migrated) and sees the
  /// store as it was when opened; its recordStep(), undoLast() and replaceState() are refused.
  /// `task` names the file's task to open (empty: its first); a name the file does not hold is
  /// an InvalidArgument listing those it does.
  static Result<KnowledgeStore> open(const std::string& path,
                                     StoreAccess access = StoreAccess::ReadWrite,
                                     std::chrono::milliseconds wait = {},
                                     const std::string& task = {});

  KnowledgeStore(KnowledgeStore&&) noexcept;
  KnowledgeStore& operator=(KnowledgeStore&&) noexcept;
  ~KnowledgeStore();

  const std::string& path() const;
  /// The task this store reads and writes.
  const std::string& task() const;
  /// Every task of the file, in the order they were added.
  Result<std::vector<TaskSummary>> tasks() const;
  /// Adds task `name` to the file, its learner starting from `initial` (any features and
  /// actions); one transaction. This store's own task is not changed. A name the file holds
  /// already, or one that is not a name (white space, separators), is an InvalidArgument.
  Status addTask(const std::string& name, const knowledge::LearnerState& initial);
  /// The learner as it was when the store was created.
  const knowledge::LearnerState& initialState() const;
  /// Where the log's later episodes start from: the initial state, or the last imported one.
  const knowledge::LearnerState& baseState() const;
  /// Episodes with an id above this one were learnt from baseState() (0: all of them).
  std::int64_t baseEpisode() const;
  /// The learner after the last recorded step.
  Result<knowledge::Learner> learner() const;
  knowledge::LearnerState currentState() const;

  /// Stores the learner's new state and the episode in one transaction; fills episode.id.
  /// When the learner made one step since the last one stored (episode.decision and its
  /// reward), only the categories that step touched are compared and written, so the cost
  /// does not grow with the graph; after anything else every category is compared.
  Status recordStep(const knowledge::Learner& after, Episode& episode);

  /// Takes back the last episode: rebuilds the learner from baseState() by replaying the
  /// episodes after baseEpisode() but the last (the learner is deterministic), stores it and
  /// returns it. Episodes before an import cannot be undone.
  Result<knowledge::Learner> undoLast();

  /// Replaces the current state (an import), keeping the log, and makes it the base that undo
  /// and replay start from; one transaction.
  Status replaceState(const knowledge::LearnerState& state);

  /// Carries the store over to `wider`, its schema with characteristics added (a color a
  /// person named, docs/file_formats.md): the initial, imported and current states get [0, 0]
  /// for each new characteristic (widenState()) and every logged object the value 0 for it,
  /// in one transaction. Replay of the widened log from the widened base must give the
  /// widened current state exactly, or nothing is written. Nothing to do when `wider` is the
  /// store's schema; a schema that does not widen it is an InvalidInput error naming both.
  Status widenSchema(const Schema& wider);

  Result<std::vector<Episode>> episodes() const;
  /// Every episode after episode `after` (0: all), oldest first, read one at a time: memory
  /// does not grow with the log. An error `visit` returns stops the reading and is returned.
  Status forEachEpisode(std::int64_t after,
                        const std::function<Status(const Episode&)>& visit) const;
  /// The episode stored for request `request_id`, if any.
  Result<std::optional<Episode>> episodeForRequest(const std::string& request_id) const;
  std::int64_t episodeCount() const;

 private:
  struct Impl;
  explicit KnowledgeStore(std::unique_ptr<Impl> impl);
  /// open() but for removing the log files a refused open made.
  static Result<KnowledgeStore> openChecked(const std::string& path,
                                            StoreAccess access,
                                            std::chrono::milliseconds wait,
                                            const std::string& task);
  std::unique_ptr<Impl> impl_;
};

/// Feeds one logged episode into a learner as it happened: perceive the features, perform the
/// logged action, give the logged reward. Returns the decision the learner made itself.
Result<knowledge::Decision> replayEpisode(knowledge::Learner& learner, const Episode& episode);

/// replayEpisode() for each episode in turn; the decisions the learner made itself.
Result<std::vector<knowledge::Decision>> replayEpisodes(knowledge::Learner& learner,
                                                        const std::vector<Episode>& episodes);

}  // namespace hybridcat::io
