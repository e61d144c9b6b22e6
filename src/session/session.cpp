#include "hybridcat/session/session.h"

#include <filesystem>
#include <utility>

namespace hybridcat::session {

struct Session::State {
  io::KnowledgeStore store;
  knowledge::Learner learner;
  std::optional<PendingDecision> pending;
};

Session::Session(std::unique_ptr<State> state) : state_(std::move(state)) {}
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;
Session::~Session() = default;

Result<Session> Session::open(const std::string& path,
                              std::chrono::milliseconds wait,
                              const std::string& task) {
  auto store = io::KnowledgeStore::open(path, io::StoreAccess::ReadWrite, wait, task);
  if (!store) return store.error();
  auto learner = store->learner();
  if (!learner) return learner.error();
  return Session(std::make_unique<State>(State{std::move(*store), std::move(*learner), {}}));
}

Result<Session> Session::create(const std::string& path, const NewStore& start) {
  auto learner = knowledge::Learner::create(start.schema, start.actions, start.options, start.seed);
  if (!learner) return learner.error();
  auto store = io::KnowledgeStore::create(path, learner->state(), start.task);
  if (!store) return store.error();
  return Session(std::make_unique<State>(State{std::move(*store), std::move(*learner), {}}));
}

namespace {

Error fixedOptions(const std::string& path) {
  return Error{ErrorCode::InvalidArgument,
               path + " exists: its options are fixed; use hybridcat replay to try others"};
}

}  // namespace

Result<Session> Session::openOrCreate(const std::string& path,
                                      const std::function<Result<NewStore>()>& start,
                                      bool options_given,
                                      bool* created,
                                      std::chrono::milliseconds wait,
                                      const std::string& task) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (created) *created = !exists;
  if (exists) {
    if (options_given) return fixedOptions(path);
    return open(path, wait, task);
  }
  auto fresh = start();
  if (!fresh) return fresh.error();
  auto made = create(path, *fresh);
  if (made || !std::filesystem::exists(path, ec)) return made;
  // Another process created the file meanwhile: it is an existing store now, opened as one
  // (and so refused, naming that process, while it writes).
  if (created) *created = false;
  if (options_given) return fixedOptions(path);
  return open(path, wait, task);
}

Result<PendingDecision> Session::present(std::span<const double> values,
                                         std::string source,
                                         std::string request_id) {
  State& s = *state_;
  if (s.pending) {
    return Error{ErrorCode::InvalidInput, "object " + std::to_string(s.learner.step()) + " (" +
                                              s.pending->source +
                                              ") still awaits its reward; answer or discard it"};
  }
  if (!request_id.empty()) {
    // The store keeps one episode per request id: the same object sent again is refused here
    // rather than at the commit, after the supervisor has answered it.
    auto stored = s.store.episodeForRequest(request_id);
    if (!stored) return stored.error();
    if (*stored) {
      return Error{ErrorCode::InvalidInput,
                   "request '" + request_id + "' was answered already (episode " +
                       std::to_string((*stored)->id) + "); it is not learnt twice"};
    }
  }
  auto decision = s.learner.perceive(values);
  if (!decision) return decision.error();
  s.pending = PendingDecision{*decision, std::vector<double>(values.begin(), values.end()),
                              std::move(source), std::move(request_id)};
  return *s.pending;
}

Result<io::Episode> Session::answer(const Feedback& feedback) {
  State& s = *state_;
  if (!s.pending) return Error{ErrorCode::InvalidInput, "no decision awaits a reward"};
  const PendingDecision pending = std::move(*s.pending);
  s.pending.reset();
  auto summary = s.learner.reward(pending.decision, feedback.reward);
  if (!summary) {
    if (auto status = discard(); !status) return status.error();
    return summary.error();
  }
  io::Episode episode;
  episode.source = pending.source;
  episode.features = pending.values;
  episode.decision = pending.decision;
  episode.performed = pending.decision.action;
  episode.reward = feedback.reward;
  episode.events.assign(s.learner.lastEvents().begin(), s.learner.lastEvents().end());
  episode.correct_action = feedback.correct_action;
  episode.request_id = pending.request_id;
  if (auto status = s.store.recordStep(s.learner, episode); !status) {
    // The step did not happen: go back to what the store holds.
    if (auto stored = s.store.learner()) s.learner = std::move(*stored);
    return status.error();
  }
  return episode;
}

Status Session::discard() {
  State& s = *state_;
  s.pending.reset();
  auto stored = s.store.learner();
  if (!stored) return stored.error();
  s.learner = std::move(*stored);
  return Ok{};
}

Result<std::int64_t> Session::undo() {
  State& s = *state_;
  if (s.pending) {
    if (auto status = discard(); !status) return status.error();
  }
  auto undone = s.store.undoLast();
  if (!undone) return undone.error();
  s.learner = std::move(*undone);
  return s.store.episodeCount();
}

Status Session::widenSchema(const Schema& wider) {
  State& s = *state_;
  if (wider == schema()) return Ok{};
  if (s.pending) {
    return Error{ErrorCode::InvalidArgument,
                 s.store.path() + ": a decision is pending; answer it before the schema widens"};
  }
  if (auto widened = s.store.widenSchema(wider); !widened) return widened;
  auto stored = s.store.learner();
  if (!stored) return stored.error();
  s.learner = std::move(*stored);
  return Ok{};
}

const std::optional<PendingDecision>& Session::pending() const { return state_->pending; }
const knowledge::Learner& Session::learner() const { return state_->learner; }
const io::KnowledgeStore& Session::store() const { return state_->store; }

}  // namespace hybridcat::session
