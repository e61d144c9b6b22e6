#include "hybridcat/eval/sorting/summary_json.h"

#include "hybridcat/eval/records_json.h"
#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::eval::sorting {

nlohmann::json sortSummaryToJson(const SortSummary& s) {
  nlohmann::json causes = nlohmann::json::object();
  for (std::size_t c = 0; c < kWrongCauseCount; ++c) {
    causes[std::string(toString(static_cast<WrongCause>(c)))] = s.mean_wrong_by_cause[c];
  }
  nlohmann::json out = {{"runs", s.runs},
                        {"mean_wrong_actions_by_cause", causes},
                        {"wrong_actions", percentilesToJson(s.wrong_actions)},
                        {"steps_to_desired", percentilesToJson(s.steps_to_desired)},
                        {"lower_bound", percentilesToJson(s.lower_bound)},
                        {"last_wrong_step", percentilesToJson(s.last_wrong_step)},
                        {"final_categories", percentilesToJson(s.final_categories)},
                        {"world_changes", percentilesToJson(s.world_changes)},
                        {"reached_fraction", s.reached_fraction}};
  if (s.miscolored_categories.count > 0) {
    out["miscolored_categories"] = percentilesToJson(s.miscolored_categories);
  }
  if (s.baseline_wrong_actions.count > 0) {
    out["baseline_linucb_wrong_actions"] = percentilesToJson(s.baseline_wrong_actions);
  }
  if (s.wrong_after_change.count > 0) {
    out["rule_change"] = {{"wrong_before", percentilesToJson(s.wrong_before_change)},
                          {"wrong_after", percentilesToJson(s.wrong_after_change)},
                          {"objects_to_stable", percentilesToJson(s.objects_to_stable)}};
    if (s.baseline_wrong_after_change.count > 0) {
      out["rule_change"]["baseline_linucb_wrong_after"] =
          percentilesToJson(s.baseline_wrong_after_change);
      out["rule_change"]["baseline_linucb_objects_to_stable"] =
          percentilesToJson(s.baseline_objects_to_stable);
    }
  }
  return out;
}

nlohmann::json sortDocument(const SortExperimentResult& result,
                            const ObjectStream& multiset,
                            const SortExperimentOptions& experiment,
                            bool steps) {
  nlohmann::json out;
  out["seed"] = experiment.seed;
  out["learner"] = io::optionsToJson(experiment.learner);
  if (experiment.rule_change) {
    out["rule_change"] = toString(*experiment.rule_change, multiset.actions);
  }
  if (experiment.reward_flip_rate > 0.0) out["reward_flip_rate"] = experiment.reward_flip_rate;
  if (experiment.scenario.miscolor > 0.0) out["miscolor"] = experiment.scenario.miscolor;
  if (experiment.scenario.second_best > 0.0) out["second_best"] = experiment.scenario.second_best;
  out["summary"] = sortSummaryToJson(result.summary);
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRecord& run : result.runs) {
    runs.push_back(runRecordToJson(run, multiset.schema, multiset.actions, steps));
  }
  out["runs"] = std::move(runs);
  return out;
}

}  // namespace hybridcat::eval::sorting
