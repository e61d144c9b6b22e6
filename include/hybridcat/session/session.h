#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/learner_options.h"
#include "hybridcat/session/feedback.h"

namespace hybridcat::session {

/// What a new knowledge store starts from.
struct NewStore {
  Schema schema = Schema::sortingScenario();
  ActionSet actions = ActionSet::sortingScenario();
  knowledge::LearnerOptions options = knowledge::LearnerOptions::defaults();
  std::uint64_t seed = 1;
  std::string task = io::kFirstTask;  ///< the name of the file's first task
};

/// The decision awaiting the supervisor's answer.
struct PendingDecision {
  knowledge::Decision decision;
  std::vector<double> values;
  std::string source;      ///< where the object came from: a file, "stdin:3", "stream.csv:7"
  std::string request_id;  ///< the request that showed it, when its sender named one
};

/// A supervisor session on one knowledge store (paper: the person beside the robot who rewards
/// each decision). One step is present() then answer(): the learner decides and explains, the
/// answer is learnt, and the step is committed to the store before answer() returns, so an
/// acknowledged step is never lost. A step that fails to commit leaves the learner as the
/// store holds it. Not thread-safe: one caller at a time.
class Session {
 public:
  /// Opens task `task` (empty: the first) of an existing store; waits up to `wait` for another
  /// writer to let it go.
  static Result<Session> open(const std::string& path,
                              std::chrono::milliseconds wait = {},
                              const std::string& task = {});
  /// Creates a store; refuses an existing file.
  static Result<Session> create(const std::string& path, const NewStore& start);
  /// Opens `path` if it exists, otherwise creates it from `start()` (called only then).
  /// `options_given`: the caller asked for learner options, which an existing store cannot
  /// take (its options are fixed; `hybridcat replay` tries others): refused. An existing file
  /// is opened on task `task` (empty: its first).
  static Result<Session> openOrCreate(const std::string& path,
                                      const std::function<Result<NewStore>()>& start,
                                      bool options_given,
                                      bool* created = nullptr,
                                      std::chrono::milliseconds wait = {},
                                      const std::string& task = {});

  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  ~Session();

  /// Shows the learner an object: its decision with the explanation, pending until answer()
  /// or discard(). Refuses values the schema does not accept, a second object while a
  /// decision is pending, and a request id the store already holds an episode for
  /// (store().episodeForRequest() gives that episode).
  Result<PendingDecision> present(std::span<const double> values,
                                  std::string source,
                                  std::string request_id = {});

  /// Learns the supervisor's answer to the pending decision and commits the step; returns the
  /// stored episode (its id, decision, reward and events).
  Result<io::Episode> answer(const Feedback& feedback);

  /// Drops the pending decision: the learner returns to what the store holds.
  Status discard();

  /// Takes back the last stored step; returns how many episodes remain.
  Result<std::int64_t> undo();

  /// Carries the store and the learner over to `wider`, the schema with characteristics
  /// added (a color a person named: KnowledgeStore::widenSchema()). Refused while a decision
  /// is pending, whose values are of the old schema.
  Status widenSchema(const Schema& wider);

  const std::optional<PendingDecision>& pending() const;
  const knowledge::Learner& learner() const;
  const io::KnowledgeStore& store() const;
  const Schema& schema() const { return learner().schema(); }
  const ActionSet& actions() const { return learner().actions(); }

 private:
  struct State;
  explicit Session(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace hybridcat::session
