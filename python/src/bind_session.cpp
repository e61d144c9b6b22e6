// hybridcat.Session and hybridcat.KnowledgeStore: the supervisor session on a knowledge file
// (what `hybridcat session` and `serve` run) and the file read on its own.

#include <pybind11/stl.h>

#include <optional>

#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/knowledge/task_transfer.h"
#include "hybridcat/session/feedback.h"
#include "hybridcat/session/session.h"
#include "views.h"

namespace hybridcat::python {
namespace {

using io::KnowledgeStore;
using session::Session;

std::string pathText(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

session::NewStore newStore(const py::object& schema,
                           const py::object& actions,
                           const py::object& options,
                           std::uint64_t seed) {
  session::NewStore start;
  if (!schema.is_none()) start.schema = schemaFrom(schema);
  if (!actions.is_none()) start.actions = actionsFrom(actions);
  start.options = optionsFrom(options);
  start.seed = seed;
  return start;
}

// The supervisor's answer: a reward (as Learner.reward takes it) or the name of the right
// action, as `hybridcat session` reads a typed word.
session::Feedback feedbackFrom(const Session& s,
                               const py::handle& answer,
                               const py::handle& correct) {
  const auto& pending = s.pending();
  if (!pending) raise({ErrorCode::InvalidInput, "no decision awaits an answer: present() first"});
  if (!correct.is_none()) {
    if (!answer.is_none()) {
      raise({ErrorCode::InvalidArgument, "answer: give a reward or correct=, not both"});
    }
    const ActionId action = valueOr(s.actions().lookup(correct.cast<std::string>()));
    return session::feedbackFromCorrect(pending->decision, action);
  }
  if (py::isinstance<py::str>(answer)) {
    return valueOr(
        session::parseFeedback(answer.cast<std::string>(), pending->decision, s.actions()));
  }
  return {rewardFrom(answer), std::nullopt};
}

py::list episodes(const KnowledgeStore& store) {
  const ActionSet& actions = store.initialState().actions;
  py::list list;
  for (const io::Episode& episode : valueOr(store.episodes())) {
    list.append(toPython(io::episodeToJson(episode, actions)));
  }
  return list;
}

std::chrono::milliseconds waitFor(double seconds) {
  if (!(seconds >= 0.0)) raise({ErrorCode::InvalidArgument, "wait: seconds >= 0"});
  return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

// A session that Python can close before the garbage collector gets to it: closing lets the
// knowledge file's writer lock go.
struct SessionHandle {
  std::optional<Session> session;

  Session& get() {
    if (!session) raise({ErrorCode::InvalidInput, "the session is closed"});
    return *session;
  }
  void close() { session.reset(); }
};

py::dict knowledge(const KnowledgeStore& store) {
  const auto learner = valueOr(store.learner());
  return toPython(io::knowledgeDocument(learner, store.episodeCount()));
}

py::list taskList(const KnowledgeStore& store) {
  py::list out;
  for (const io::TaskSummary& t : valueOr(store.tasks())) {
    py::dict task;
    task["name"] = t.name;
    task["actions"] = t.actions;
    task["episodes"] = t.episodes;
    task["categories"] = t.categories;
    task["step"] = t.step;
    out.append(task);
  }
  return out;
}

void addTask(KnowledgeStore& store,
             const std::string& name,
             const std::vector<std::string>& actions,
             const std::string& categories,
             const std::string& weights,
             std::uint64_t seed,
             bool from_nothing) {
  auto argument = [](const std::string& what, const Error& error) {
    return Error{ErrorCode::InvalidArgument, what + ": " + error.message};
  };
  auto set = ActionSet::create(actions);
  if (!set) raise(argument("actions", set.error()));
  auto from = fromString<knowledge::TransferCategories>(categories);
  if (!from) raise(argument("categories", from.error()));
  auto keep = fromString<knowledge::TransferWeights>(weights);
  if (!keep) raise(argument("weights", keep.error()));
  const knowledge::LearnerState source = store.currentState();
  // From nothing: this task's features and options, none of its categories.
  const knowledge::LearnerState start =
      from_nothing
          ? valueOr(knowledge::Learner::create(source.schema, *set, source.options, seed)).state()
          : valueOr(knowledge::transferredState(source, *set, {*from, *keep}, seed));
  check(store.addTask(name, start));
}

}  // namespace

void bindSession(py::module_& module) {
  py::class_<KnowledgeStore>(module, "KnowledgeStore", R"(
A knowledge file (SQLite): the learner's state and every episode that made it. Opened for
reading by default, beside a session that writes it.)")
      .def_static(
          "open",
          [](const py::handle& path, bool read_only, const std::string& task) {
            return valueOr(KnowledgeStore::open(
                pathText(path), read_only ? io::StoreAccess::ReadOnly : io::StoreAccess::ReadWrite,
                {}, task));
          },
          py::arg("path"), py::arg("read_only") = true, py::arg("task") = "",
          "Opens task `task` of a knowledge file (empty: its first).")
      .def_property_readonly("path", &KnowledgeStore::path)
      .def_property_readonly("task", &KnowledgeStore::task, "The file's task this store reads.")
      .def("tasks", &taskList,
           "The file's tasks in the order they were added, as `hybridcat kb tasks --json` "
           "lists them.")
      .def("add_task", &addTask, py::arg("name"), py::arg("actions"),
           py::arg("categories") = "combinations", py::arg("weights") = "reset",
           py::arg("seed") = 1, py::arg("from_nothing") = false,
           "Adds task `name` to the file (opened with read_only=False): a learner with these "
           "actions starting from this task's categories without their experiences, as "
           "`hybridcat kb new-task --name` (docs/algorithm.md, D57, D59); with from_nothing, "
           "from no categories.")
      .def_property_readonly("episode_count", &KnowledgeStore::episodeCount)
      .def("episodes", &episodes,
           "Every stored episode, oldest first, as `hybridcat kb history --json` lists them.")
      .def(
          "learner", [](const KnowledgeStore& s) { return valueOr(s.learner()); },
          "The learner as the file holds it (a copy).")
      .def("knowledge", &knowledge, "The knowledge as `hybridcat kb show --json` prints it.");

  py::class_<SessionHandle>(module, "Session", R"(
A supervisor session on a knowledge file: present() shows an object, answer() learns the
supervisor's answer and commits the step before it returns, so an answered step is never lost.
One writer per file: a second session on it raises IoError naming the process that has it,
until close() (or the end of a with block) lets the file go.

    with hybridcat.Session.open_or_create("kb.db") as session:
        decision = session.present({"color": [1, 0, 0, 0], "shape": [1, 0]}, source="camera")
        session.answer("+")            # or "-", "fruit-basket", correct="fruit-basket"
)")
      .def_static(
          "open",
          [](const py::handle& path, double wait, const std::string& task) {
            const std::string file = pathText(path);
            const auto patience = waitFor(wait);
            Result<Session> opened = Error{};
            {
              py::gil_scoped_release release;  // the wait may be long
              opened = Session::open(file, patience, task);
            }
            return SessionHandle{valueOr(std::move(opened))};
          },
          py::arg("path"), py::arg("wait") = 0.0, py::arg("task") = "",
          "Opens task `task` (empty: the first) of an existing knowledge file; waits up to "
          "`wait` seconds for another writer to let it go.")
      .def_static(
          "create",
          [](const py::handle& path, const py::object& schema, const py::object& actions,
             const py::object& options, std::uint64_t seed, const std::string& task) {
            session::NewStore start = newStore(schema, actions, options, seed);
            start.task = task;
            return SessionHandle{valueOr(Session::create(pathText(path), start))};
          },
          py::arg("path"), py::arg("schema") = py::none(), py::arg("actions") = py::none(),
          py::arg("options") = "default", py::arg("seed") = 1, py::arg("task") = io::kFirstTask,
          "Creates a knowledge file (refuses an existing one) for a new learner, as its task "
          "`task`.")
      .def_static(
          "open_or_create",
          [](const py::handle& path, const py::object& schema, const py::object& actions,
             const py::object& options, std::uint64_t seed, double wait, const std::string& task) {
            // Read before the file is touched, so that a bad argument creates nothing.
            session::NewStore start =
                newStore(schema, actions, options.is_none() ? py::str("default") : options, seed);
            if (!task.empty()) start.task = task;
            return SessionHandle{valueOr(Session::openOrCreate(
                pathText(path), [&start]() -> Result<session::NewStore> { return start; },
                !options.is_none(), nullptr, waitFor(wait), task))};
          },
          py::arg("path"), py::arg("schema") = py::none(), py::arg("actions") = py::none(),
          py::arg("options") = py::none(), py::arg("seed") = 1, py::arg("wait") = 0.0,
          py::arg("task") = "",
          "Opens the file's task `task` (empty: its first) if the file exists, else creates it "
          "from these (the defaults when options is None) as that task. An existing file keeps "
          "its options: giving options for one is refused.")
      .def(
          "present",
          [](SessionHandle& h, const py::handle& values, const std::string& source,
             const std::string& request_id) {
            Session& s = h.get();
            const auto object = objectValues(values, s.schema());
            const auto pending = valueOr(s.present(object, source, request_id));
            return DecisionView{pending.decision, s.actions()};
          },
          py::arg("values"), py::arg("source") = "python", py::arg("request_id") = "",
          "Shows the learner an object; its decision waits for answer() or discard(). A "
          "request_id names the object, so that the same object sent again is not learnt twice.")
      .def(
          "answer",
          [](SessionHandle& h, const py::object& answer, const py::object& correct) {
            Session& s = h.get();
            const auto feedback = feedbackFrom(s, answer, correct);
            return toPython(io::episodeToJson(valueOr(s.answer(feedback)), s.actions()));
          },
          py::arg("answer") = py::none(), py::kw_only(), py::arg("correct") = py::none(),
          "Learns the answer (a reward, or the right action's name) and commits the step; "
          "returns the stored episode.")
      .def(
          "discard", [](SessionHandle& h) { check(h.get().discard()); },
          "Drops the pending decision; the learner returns to what the file holds.")
      .def(
          "undo", [](SessionHandle& h) { return valueOr(h.get().undo()); },
          "Takes back the last stored step; returns how many episodes remain.")
      .def(
          "widen_schema",
          [](SessionHandle& h, const py::handle& schema) {
            check(h.get().widenSchema(schemaFrom(schema)));
          },
          py::arg("schema"),
          "Carries the file over to its features with characteristics added (a color a person "
          "named, e.g. {'color': [..., 'orange'], 'shape': [...]}): 0 for them in every "
          "category and stored object, every past decision the same. Anything but such a "
          "widening is refused.")
      .def_property_readonly(
          "schema", [](SessionHandle& h) { return schemaToPython(h.get().schema()); },
          "The features and their characteristics, in order.")
      .def_property_readonly(
          "pending",
          [](SessionHandle& h) -> py::object {
            const Session& s = h.get();
            if (!s.pending()) return py::none();
            return py::cast(DecisionView{s.pending()->decision, s.actions()});
          },
          "The decision awaiting an answer, or None.")
      .def_property_readonly(
          "learner", [](SessionHandle& h) { return h.get().learner(); },
          "A copy of the learner as it stands.")
      .def_property_readonly("path", [](SessionHandle& h) { return h.get().store().path(); })
      .def_property_readonly("task", [](SessionHandle& h) { return h.get().store().task(); })
      .def_property_readonly("episode_count",
                             [](SessionHandle& h) { return h.get().store().episodeCount(); })
      .def(
          "episodes", [](SessionHandle& h) { return episodes(h.get().store()); },
          "Every stored episode, oldest first.")
      .def(
          "episode_for_request",
          [](SessionHandle& h, const std::string& request_id) -> py::object {
            Session& s = h.get();
            const auto stored = valueOr(s.store().episodeForRequest(request_id));
            if (!stored) return py::none();
            return toPython(io::episodeToJson(*stored, s.actions()));
          },
          py::arg("request_id"),
          "The stored episode of a request id, or None: what a robot that sent an object again "
          "(after a lost answer) was told.")
      .def_property_readonly("closed", [](const SessionHandle& h) { return !h.session; })
      .def("close", &SessionHandle::close,
           "Drops a pending decision and lets the file go; every answered step is stored.")
      .def(
          "__enter__", [](SessionHandle& h) -> SessionHandle& { return h; },
          py::return_value_policy::reference)
      .def("__exit__", [](SessionHandle& h, const py::args&) { h.close(); });
}

}  // namespace hybridcat::python
