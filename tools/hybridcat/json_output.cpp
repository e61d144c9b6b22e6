#include "json_output.h"

#include <cmath>

namespace hybridcat::cli {
namespace {

nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

std::vector<std::string> attributeNames(const Schema& schema) {
  std::vector<std::string> names;
  for (const auto& feature : schema.features()) names.push_back(feature.name);
  names.emplace_back("experience");
  return names;
}

nlohmann::json toJson(const eval::Percentiles& p) {
  return {{"median", finiteOrNull(p.median)},
          {"p10", finiteOrNull(p.p10)},
          {"p90", finiteOrNull(p.p90)}};
}

nlohmann::json toJson(const eval::sorting::SortSummary& s) {
  nlohmann::json causes = nlohmann::json::object();
  for (std::size_t c = 0; c < eval::kWrongCauseCount; ++c) {
    causes[std::string(eval::toString(static_cast<eval::WrongCause>(c)))] =
        s.mean_wrong_by_cause[c];
  }
  nlohmann::json out = {{"runs", s.runs},
                        {"mean_wrong_actions_by_cause", causes},
                        {"wrong_actions", toJson(s.wrong_actions)},
                        {"steps_to_desired", toJson(s.steps_to_desired)},
                        {"lower_bound", toJson(s.lower_bound)},
                        {"last_wrong_step", toJson(s.last_wrong_step)},
                        {"final_categories", toJson(s.final_categories)},
                        {"reached_fraction", s.reached_fraction}};
  if (s.baseline_wrong_actions.count > 0) {
    out["baseline_linucb_wrong_actions"] = toJson(s.baseline_wrong_actions);
  }
  if (s.wrong_after_change.count > 0) {
    out["rule_change"] = {{"wrong_before", toJson(s.wrong_before_change)},
                          {"wrong_after", toJson(s.wrong_after_change)},
                          {"objects_to_stable", toJson(s.objects_to_stable)}};
    if (s.baseline_wrong_after_change.count > 0) {
      out["rule_change"]["baseline_linucb_wrong_after"] = toJson(s.baseline_wrong_after_change);
      out["rule_change"]["baseline_linucb_objects_to_stable"] =
          toJson(s.baseline_objects_to_stable);
    }
  }
  return out;
}

nlohmann::json toJson(const knowledge::LearnerOptions& options) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& parameter : knowledge::learnerParameters()) {
    const std::string value = knowledge::getParameter(options, parameter.name).value();
    if (parameter.numeric) {
      out[parameter.name] = std::stod(value);
    } else {
      out[parameter.name] = value;
    }
  }
  return out;
}

nlohmann::json toJson(const eval::RunRecord& run,
                      const Schema& schema,
                      const ActionSet& actions,
                      bool with_steps) {
  const auto& m = run.measures;
  nlohmann::json out;
  out["seed"] = run.seed;
  out["steps"] = m.steps;
  out["wrong_actions"] = m.wrong_actions;
  out["steps_to_desired"] =
      m.steps_to_desired ? nlohmann::json(*m.steps_to_desired) : nlohmann::json(nullptr);
  out["lower_bound"] = m.lower_bound;
  out["reached"] = m.reached;
  out["last_wrong_step"] = m.last_wrong_step;
  nlohmann::json causes = nlohmann::json::object();
  for (std::size_t c = 0; c < eval::kWrongCauseCount; ++c) {
    causes[std::string(eval::toString(static_cast<eval::WrongCause>(c)))] = m.wrong_by_cause[c];
  }
  out["wrong_actions_by_cause"] = causes;
  if (run.baseline) out["baseline_linucb_wrong_actions"] = run.baseline->wrong_actions;
  if (run.change) {
    out["rule_change"] = {{"wrong_before", run.change->wrong_before},
                          {"wrong_after", run.change->wrong_after},
                          {"objects_to_stable", run.change->objects_to_stable}};
    if (run.baseline_change) {
      out["rule_change"]["baseline_linucb_wrong_after"] = run.baseline_change->wrong_after;
      out["rule_change"]["baseline_linucb_objects_to_stable"] =
          run.baseline_change->objects_to_stable;
    }
  }
  nlohmann::json categories = nlohmann::json::array();
  for (const auto& category : run.categories) {
    nlohmann::json members = nlohmann::json::object();
    for (const auto& [type, count] : category.members) members[type] = count;
    nlohmann::json experiences = nlohmann::json::object();
    for (std::size_t a = 0; a < category.experiences.size(); ++a) {
      if (category.experiences[a] != knowledge::Experience::None) {
        experiences[actions.name(a)] = std::string(knowledge::toString(category.experiences[a]));
      }
    }
    categories.push_back({{"id", category.id},
                          {"objects", category.objects},
                          {"members", members},
                          {"experiences", experiences}});
  }
  out["categories"] = categories;
  nlohmann::json weights = nlohmann::json::object();
  const auto names = attributeNames(schema);
  for (std::size_t i = 0; i < run.weights.size() && i < names.size(); ++i) {
    weights[names[i]] = run.weights[i];
  }
  out["weights"] = weights;
  if (with_steps) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& step : run.steps) {
      nlohmann::json s{{"step", step.step},
                       {"type", step.type},
                       {"category", step.decision.category},
                       {"new_category", step.decision.new_category},
                       {"action", actions.name(step.decision.action)},
                       {"rule", std::string(knowledge::toString(step.decision.rule))},
                       {"correct_action", actions.name(step.correct_action)},
                       {"wrong", step.wrong},
                       {"desired", step.desired},
                       {"categories", step.categories}};
      if (step.decision.analogy != knowledge::kNoCategory) {
        s["analogy"] = step.decision.analogy;
        s["analogy_similarity"] = step.decision.analogy_similarity;
      }
      steps.push_back(std::move(s));
    }
    out["trace"] = steps;
  }
  return out;
}

}  // namespace hybridcat::cli
