#include "hybridcat/eval/run_record.h"

#include <algorithm>
#include <set>

namespace hybridcat::eval {

namespace {

constexpr EnumNames<WrongCause, kWrongCauseCount> kWrongCauseNames{
    "wrong-action cause",
    {{{WrongCause::FirstGuess, "first-guess"},
      {WrongCause::Retry, "retry"},
      {WrongCause::Analogy, "analogy"},
      {WrongCause::OwnExperience, "own-experience"},
      {WrongCause::Exploration, "exploration"}}}};

}  // namespace

const EnumNames<WrongCause, kWrongCauseCount>& enumNames(WrongCause) { return kWrongCauseNames; }
std::string_view toString(WrongCause cause) { return kWrongCauseNames.name(cause); }

WrongCause wrongCause(const knowledge::Decision& decision) {
  using knowledge::SelectionRule;
  switch (decision.rule) {
    case SelectionRule::OwnExperience:
      return WrongCause::OwnExperience;
    case SelectionRule::Analogy:
      return WrongCause::Analogy;
    case SelectionRule::Exploration:
      return WrongCause::Exploration;
    case SelectionRule::Untried:
    case SelectionRule::AllNegative:
    case SelectionRule::RetryFailed:
      break;
  }
  return decision.new_category ? WrongCause::FirstGuess : WrongCause::Retry;
}

RunMeasures computeMeasures(const std::vector<StepRecord>& steps,
                            const std::vector<std::size_t>& desired_class_of_step) {
  RunMeasures measures;
  measures.steps = steps.size();
  const std::set<std::size_t> all_classes(desired_class_of_step.begin(),
                                          desired_class_of_step.end());
  std::set<std::size_t> seen;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (seen.insert(desired_class_of_step[i]).second && seen.size() == all_classes.size()) {
      measures.lower_bound = steps[i].step;
    }
    if (steps[i].wrong) {
      ++measures.wrong_actions;
      measures.last_wrong_step = steps[i].step;
      ++measures.wrong_by_cause[static_cast<std::size_t>(wrongCause(steps[i].decision))];
    }
  }
  // The desired state must hold from some step to the end of the run.
  std::optional<std::uint64_t> from;
  for (const StepRecord& step : steps) {
    if (!step.desired) {
      from.reset();
    } else if (!from) {
      from = step.step;
    }
  }
  // The desired categories exist only once every class has been presented, so a partition
  // that was right from the start counts from the lower bound.
  if (from) from = std::max(*from, measures.lower_bound);
  measures.steps_to_desired = from;
  measures.reached = from.has_value();
  return measures;
}

ChangeMeasures changeMeasures(const std::vector<char>& wrong_at_step, std::size_t at_object) {
  ChangeMeasures measures;
  const std::size_t first_changed = at_object == 0 ? 0 : at_object - 1;
  for (std::size_t i = 0; i < wrong_at_step.size(); ++i) {
    if (!wrong_at_step[i]) continue;
    if (i < first_changed) {
      ++measures.wrong_before;
    } else {
      ++measures.wrong_after;
      measures.objects_to_stable = i - first_changed + 1;
    }
  }
  return measures;
}

}  // namespace hybridcat::eval
