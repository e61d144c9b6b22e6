#include "hybridcat/eval/records_json.h"

#include <cmath>
#include <string>

#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::eval {
namespace {

nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json percentilesToJson(const Percentiles& p) {
  return {{"median", finiteOrNull(p.median)},
          {"p10", finiteOrNull(p.p10)},
          {"p90", finiteOrNull(p.p90)}};
}

nlohmann::json runRecordToJson(const RunRecord& run,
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
  out["world_changes"] = run.world_changes;
  nlohmann::json causes = nlohmann::json::object();
  for (std::size_t c = 0; c < kWrongCauseCount; ++c) {
    causes[std::string(toString(static_cast<WrongCause>(c)))] = m.wrong_by_cause[c];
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
  out["weights"] = io::weightsToJson(run.weights, schema);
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
      // Only an inconsistent supervisor flips rewards; other traces stay as they were.
      if (step.reward_flipped) s["reward_flipped"] = true;
      if (step.world_changed) s["world_changed"] = true;
      // Graded rewards only (D53): +1 and -1 are what `wrong` and `reward_flipped` say.
      if (step.reward != 1.0 && step.reward != -1.0) s["reward"] = step.reward;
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

void writeRunsCsv(const std::vector<RunRecord>& runs, std::ostream& out) {
  // The baseline's and the rule change's columns are empty when they were not measured.
  out << "run,seed,steps,wrong_actions,steps_to_desired,lower_bound,reached,last_wrong_step,"
         "final_categories,baseline_wrong_actions,wrong_before_change,wrong_after_change,"
         "objects_to_stable,baseline_wrong_after_change,world_changes\n";
  auto optional = [](bool known, std::uint64_t value) {
    return known ? std::to_string(value) : std::string();
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& run = runs[i];
    const auto& m = run.measures;
    const auto change = run.change.value_or(ChangeMeasures{});
    out << i + 1 << ',' << run.seed << ',' << m.steps << ',' << m.wrong_actions << ','
        << (m.steps_to_desired ? std::to_string(*m.steps_to_desired) : "") << ',' << m.lower_bound
        << ',' << (m.reached ? 1 : 0) << ',' << m.last_wrong_step << ',' << run.categories.size()
        << ',' << optional(run.baseline.has_value(), run.baseline.value_or(m).wrong_actions) << ','
        << optional(run.change.has_value(), change.wrong_before) << ','
        << optional(run.change.has_value(), change.wrong_after) << ','
        << optional(run.change.has_value(), change.objects_to_stable) << ','
        << optional(run.baseline_change.has_value(),
                    run.baseline_change.value_or(ChangeMeasures{}).wrong_after)
        << ',' << run.world_changes << '\n';
  }
}

}  // namespace hybridcat::eval
