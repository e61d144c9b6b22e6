// hybridcat.Decision and hybridcat.Category.

#include "views.h"

#include <pybind11/stl.h>

#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::python {

py::object categoryId(knowledge::CategoryId id) {
  if (id == knowledge::kNoCategory) return py::none();
  return py::int_(id);
}

namespace {

py::dict intervalVectorToDict(const knowledge::IntervalVector& vector) {
  std::vector<double> lower, upper;
  for (const auto& bound : vector.bounds) {
    lower.push_back(bound.lower);
    upper.push_back(bound.upper);
  }
  py::dict dict;
  dict["lower"] = lower;
  dict["upper"] = upper;
  dict["count"] = vector.count;
  return dict;
}

py::dict categoryFeatures(const CategoryView& view) {
  py::dict dict;
  for (std::size_t f = 0; f < view.schema.featureCount(); ++f) {
    py::list vectors;
    for (const auto& vector : view.category.features[f])
      vectors.append(intervalVectorToDict(vector));
    dict[py::str(view.schema.feature(f).name)] = vectors;
  }
  return dict;
}

// With reward_values = estimate: per counted action its mean reward and how many it heard.
py::dict categoryEstimates(const CategoryView& view) {
  py::dict dict;
  const knowledge::Category& c = view.category;
  for (ActionId a = 0; a < c.rewarded.size(); ++a) {
    if (c.rewarded[a] == 0) continue;
    py::dict estimate;
    estimate["mean"] = c.estimates[a];
    estimate["rewards"] = c.rewarded[a];
    dict[py::str(view.actions.name(a))] = estimate;
  }
  return dict;
}

py::dict categoryExperiences(const CategoryView& view) {
  py::dict dict;
  for (ActionId a = 0; a < view.actions.size(); ++a) {
    dict[py::str(view.actions.name(a))] = std::string(toString(view.category.experiences[a]));
  }
  return dict;
}

}  // namespace

void bindViews(py::module_& module) {
  py::class_<DecisionView>(module, "Decision", "What the learner decided for an object, and why.")
      .def_property_readonly(
          "step", [](const DecisionView& v) { return v.decision.step; },
          "1 for the first object perceived, and so on.")
      .def_property_readonly(
          "category", [](const DecisionView& v) { return v.decision.category; },
          "The category the object was counted in.")
      .def_property_readonly(
          "new_category", [](const DecisionView& v) { return v.decision.new_category; },
          "True when the object fitted nothing and founded its category.")
      .def_property_readonly(
          "action", [](const DecisionView& v) { return v.actions.name(v.decision.action); },
          "The chosen action's name.")
      .def_property_readonly(
          "action_index", [](const DecisionView& v) { return v.decision.action; },
          "The chosen action's index in the learner's actions.")
      .def_property_readonly(
          "rule", [](const DecisionView& v) { return std::string(toString(v.decision.rule)); },
          "Which selection rule chose it: own-experience, analogy, untried, all-negative, "
          "retry-failed, exploration.")
      .def_property_readonly(
          "lender", [](const DecisionView& v) { return categoryId(v.decision.analogy); },
          "For an analogy, the category whose experience was borrowed.")
      .def_property_readonly(
          "lender_similarity", [](const DecisionView& v) { return v.decision.analogy_similarity; },
          "The lender's normalised similarity to the object's category.")
      .def_property_readonly(
          "most_similar", [](const DecisionView& v) { return categoryId(v.decision.most_similar); },
          "The most similar other category (None when there is none).")
      .def_property_readonly(
          "most_similar_similarity",
          [](const DecisionView& v) { return v.decision.most_similar_similarity; })
      .def(
          "to_dict",
          [](const DecisionView& v) { return toPython(io::decisionToJson(v.decision, v.actions)); },
          "The decision as `--json` writes it.")
      .def("__eq__",
           [](const DecisionView& a, const DecisionView& b) {
             return a.decision == b.decision && a.actions == b.actions;
           })
      .def("__repr__", [](const DecisionView& v) {
        return "Decision(step=" + std::to_string(v.decision.step) +
               ", category=" + std::to_string(v.decision.category) + ", action='" +
               v.actions.name(v.decision.action) + "', rule='" +
               std::string(toString(v.decision.rule)) + "')";
      });

  py::class_<CategoryView>(module, "Category",
                           "An object category: interval vectors per feature and an experience "
                           "per action.")
      .def_property_readonly("id", [](const CategoryView& v) { return v.category.id; })
      .def_property_readonly(
          "objects", [](const CategoryView& v) { return v.category.objects; },
          "How many objects it holds.")
      .def_property_readonly("features", &categoryFeatures,
                             "Per feature, its interval vectors: lower and upper bounds per "
                             "characteristic and how many objects each holds.")
      .def_property_readonly("experiences", &categoryExperiences,
                             "Per action: 'positive', 'negative', 'neutral' or 'none'.")
      .def_property_readonly("estimates", &categoryEstimates,
                             "With reward_values = estimate: per action rewarded since its "
                             "experience was set, {'mean': the mean reward, 'rewards': how "
                             "many}; a graded reward (0.5: good, not the best) shows here.")
      .def_property_readonly(
          "joints",
          [](const CategoryView& v) { return toPython(io::jointsToJson(v.category.joints)); },
          "With fit_test = joint-first: the combinations of its vectors its objects showed, "
          "each {'count': n, 'vectors': [one index into features per feature]}; empty for the "
          "paper's fit test.")
      .def_property_readonly(
          "last_seen",
          [](const CategoryView& v) -> py::object {
            if (v.category.last_seen == 0) return py::none();
            return py::cast(v.category.last_seen);
          },
          "With decay = unseen: the step of the latest object counted in it (None without "
          "decay); a category unseen for longer than its objects make likely fades.")
      .def_property_readonly(
          "first_seen",
          [](const CategoryView& v) -> py::object {
            if (v.category.last_seen == 0) return py::none();
            return py::cast(v.category.first_seen);
          },
          "With decay = unseen: the step of its first object (None without decay).")
      .def(
          "fits",
          [](const CategoryView& v, const py::handle& values) {
            return knowledge::fits(v.category, v.schema, objectValues(values, v.schema));
          },
          py::arg("values"),
          "Whether an object's values lie in one interval vector per feature (in one joint's "
          "vectors, when it has joints).")
      .def("__repr__", [](const CategoryView& v) {
        return "Category(id=" + std::to_string(v.category.id) +
               ", objects=" + std::to_string(v.category.objects) + ")";
      });
}

}  // namespace hybridcat::python
