// hybridcat.Learner: the paper's knowledge unit, one step being perceive() then reward().

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/task_transfer.h"
#include "hybridcat/knowledge/weights.h"
#include "views.h"

namespace hybridcat::python {
namespace {

using knowledge::Learner;

DecisionView view(const Learner& learner, const knowledge::Decision& decision) {
  return {decision, learner.actions()};
}

py::dict rewardSummary(const knowledge::RewardSummary& summary) {
  py::dict dict;
  dict["experience_changed"] = summary.experience_changed;
  dict["split"] = summary.split;
  dict["merges"] = summary.merges;
  dict["weight_adaptions"] = summary.weight_adaptions;
  dict["doubted"] = summary.doubted;
  dict["faded"] = summary.faded;
  dict["object_category"] = categoryId(summary.object_category);
  return dict;
}

py::dict reward(Learner& learner, const py::handle& given, const py::handle& performed) {
  const knowledge::Decision* pending = learner.pendingDecision();
  if (pending == nullptr) {
    raise({ErrorCode::InvalidInput, "no decision awaits a reward: call perceive() first"});
  }
  knowledge::Decision decision = *pending;
  const double value = rewardFrom(given);
  if (!performed.is_none()) {
    decision.action = valueOr(learner.actions().lookup(performed.cast<std::string>()));
  }
  return rewardSummary(valueOr(learner.reward(decision, value)));
}

py::dict weights(const Learner& learner) {
  const auto names = knowledge::weightNames(learner.schema());
  const auto values = learner.weights();
  py::dict dict;
  for (std::size_t i = 0; i < names.size(); ++i) dict[py::str(names[i])] = values[i];
  return dict;
}

py::list categories(const Learner& learner) {
  py::list list;
  for (const auto id : learner.categoryIds()) {
    list.append(CategoryView{*learner.findCategory(id), learner.schema(), learner.actions()});
  }
  return list;
}

py::array_t<double> similarityMatrix(const Learner& learner) {
  const auto ids = learner.categoryIds();
  const auto n = static_cast<py::ssize_t>(ids.size());
  py::array_t<double> matrix({n, n});
  const auto values = learner.similarityMatrix();
  std::copy(values.begin(), values.end(), matrix.mutable_data());
  return matrix;
}

knowledge::CategoryId knownCategory(const Learner& learner, knowledge::CategoryId id) {
  if (learner.findCategory(id) == nullptr) {
    raise({ErrorCode::InvalidArgument, "category " + std::to_string(id) + " does not exist"});
  }
  return id;
}

}  // namespace

void bindLearner(py::module_& module) {
  bindViews(module);
  py::class_<Learner>(module, "Learner", R"(
The symbolic knowledge unit (paper: Knowledge Management): categories of objects, what each
action did for them, and the weights of the features, learnt online from rewards.

    learner = hybridcat.Learner()                 # the sorting scenario, default options
    decision = learner.perceive({"color": [1, 0, 0, 0], "shape": [1, 0]})
    learner.reward("+")                            # or "-", 1, -1, 0.5, True, ...

Bad input raises a hybridcat.Error subclass and leaves the learner unchanged. A Learner is a
value: copy.copy() copies the whole knowledge.)")
      .def(py::init([](const py::object& schema, const py::object& actions,
                       const py::object& options, std::uint64_t seed) {
             return valueOr(Learner::create(
                 schema.is_none() ? Schema::sortingScenario() : schemaFrom(schema),
                 actions.is_none() ? ActionSet::sortingScenario() : actionsFrom(actions),
                 optionsFrom(options), seed));
           }),
           py::arg("schema") = py::none(), py::arg("actions") = py::none(),
           py::arg("options") = "default", py::arg("seed") = 1,
           "schema: dict of feature name to characteristic names (the sorting scenario's when "
           "None); actions: list of names; options: LearnerOptions or a preset's name; seed: "
           "drives every random choice.")
      .def_static(
          "from_state",
          [](const py::handle& state) {
            return valueOr(Learner::fromState(valueOr(io::knowledgeFromJson(fromPython(state)))));
          },
          py::arg("state"), "A learner from a state() dict (or a `kb export` file, loaded).")
      .def(
          "perceive",
          [](Learner& learner, const py::handle& values) {
            const auto object = objectValues(values, learner.schema());
            return view(learner, valueOr(learner.perceive(object)));
          },
          py::arg("values"),
          "Perceives one object (a dict of feature name to values, or one flat sequence) and "
          "decides its action. The decision waits for reward().")
      .def("reward", &reward, py::arg("reward"), py::arg("performed") = py::none(),
           "Learns the reward of the pending decision; `performed` names the action actually "
           "taken when it was not the chosen one. Returns what the reward changed.")
      .def_property_readonly(
          "pending",
          [](const Learner& learner) -> py::object {
            const auto* pending = learner.pendingDecision();
            if (pending == nullptr) return py::none();
            return py::cast(view(learner, *pending));
          },
          "The decision awaiting its reward, or None.")
      .def_property_readonly(
          "events",
          [](const Learner& learner) {
            const auto events = learner.lastEvents();
            return toPython(io::eventsToJson({events.begin(), events.end()}));
          },
          "The structural events of the latest perceive() or reward(): created, assigned, "
          "split, merged, removed, weights-adapted, world-changed, relearned, doubted, faded.")
      .def_property_readonly("categories", &categories, "The categories, oldest first.")
      .def(
          "category",
          [](const Learner& learner, knowledge::CategoryId id) {
            return CategoryView{*learner.findCategory(knownCategory(learner, id)), learner.schema(),
                                learner.actions()};
          },
          py::arg("id"))
      .def_property_readonly("category_ids", &Learner::categoryIds)
      .def_property_readonly("weights", &weights,
                             "One weight per feature, then the experience weight.")
      .def(
          "similarity",
          [](const Learner& learner, knowledge::CategoryId a, knowledge::CategoryId b) {
            return learner.similarity(knownCategory(learner, a), knownCategory(learner, b));
          },
          py::arg("a"), py::arg("b"), "Normalised similarity of two categories, in [-1, 1].")
      .def("similarity_matrix", &similarityMatrix,
           "The similarities of all categories (rows and columns in category_ids order).")
      .def_property_readonly("step", &Learner::step, "Objects perceived so far.")
      .def_property_readonly("category_count", &Learner::categoryCount)
      .def_property_readonly("options", &Learner::options, "A copy of the learner's options.")
      .def_property_readonly("active_options", &Learner::activeOptions,
                             "The options as the learner applies them now: once its world has "
                             "changed volatile_after times (volatility = relearn), theta_mc, "
                             "delta_aw, theta_wc and weight_evidence as `relearning` has them.")
      .def_property_readonly("world_changes", &Learner::worldChanges,
                             "World changes noticed so far.")
      .def_property_readonly("schema", [](const Learner& l) { return schemaToPython(l.schema()); })
      .def_property_readonly("actions", [](const Learner& l) { return l.actions().names(); })
      .def(
          "for_new_task",
          [](const Learner& learner, const py::object& actions, const std::string& categories,
             const std::string& weights, std::uint64_t seed) {
            const knowledge::TransferOptions transfer{
                valueOr(fromString<knowledge::TransferCategories>(categories)),
                valueOr(fromString<knowledge::TransferWeights>(weights))};
            return valueOr(Learner::fromState(valueOr(knowledge::transferredState(
                learner.state(), actionsFrom(actions), transfer, seed))));
          },
          py::arg("actions"), py::arg("categories") = "combinations", py::arg("weights") = "reset",
          py::arg("seed") = 1,
          "A learner for another task on the same objects (docs/algorithm.md, D57): this one's "
          "categories without their experiences (categories: 'combinations', each combination "
          "of vectors their objects showed a category of its own, or 'as-formed'), its options, "
          "the weights reset or kept ('reset', 'keep'), and the new task's actions. The two are "
          "separate values: the new task's rewards never change this learner.")
      .def(
          "state",
          [](const Learner& learner) { return toPython(io::knowledgeToJson(learner.state())); },
          "The knowledge as a dict, in the format of `hybridcat kb export`.")
      .def("copy", [](const Learner& learner) { return learner; })
      .def("__copy__", [](const Learner& learner) { return learner; })
      .def(
          "__deepcopy__", [](const Learner& learner, const py::dict&) { return learner; },
          py::arg("memo"))
      .def("__repr__", [](const Learner& learner) {
        return "Learner(step=" + std::to_string(learner.step()) +
               ", categories=" + std::to_string(learner.categoryCount()) + ")";
      });
}

}  // namespace hybridcat::python
