#include "hybridcat/eval/stream_run.h"

#include <algorithm>

#include "hybridcat/eval/membership.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/knowledge/learner.h"

namespace hybridcat::eval {

using namespace knowledge;

Result<RunRecord> runStream(const ObjectStream& stream,
                            const LearnerOptions& options,
                            std::uint64_t seed,
                            std::span<const char> flipped) {
  auto created = Learner::create(stream.schema, stream.actions, options, seed);
  if (!created) return created.error();
  auto record = runStreamWith(*created, stream, flipped);
  if (record) record->seed = seed;
  return record;
}

Result<RunRecord> runStreamWith(Learner& learner,
                                const ObjectStream& stream,
                                std::span<const char> flipped) {
  if (!flipped.empty() && flipped.size() != stream.items.size()) {
    return Error{ErrorCode::InvalidArgument, "run: " + std::to_string(flipped.size()) +
                                                 " reward flags for " +
                                                 std::to_string(stream.items.size()) + " objects"};
  }
  if (learner.schema() != stream.schema || learner.actions() != stream.actions) {
    return Error{ErrorCode::InvalidArgument,
                 "run: the stream's features or actions are not the learner's"};
  }
  // A learner that knew categories before counts its steps on from where it was.
  const std::uint64_t steps_before = learner.step();
  const std::uint64_t changes_before = learner.worldChanges();
  RunRecord record;
  record.steps.reserve(stream.items.size());
  std::vector<std::size_t> classes;
  classes.reserve(stream.items.size());
  MembershipTracker tracker;
  learner.setEventListener([&tracker](const Event& event) { tracker.apply(event); });

  for (std::size_t i = 0; i < stream.items.size(); ++i) {
    const StreamItem& item = stream.items[i];
    if (item.correct_action >= stream.actions.size()) {
      return Error{ErrorCode::InvalidInput,
                   "object " + std::to_string(i + 1) + ": correct action out of range"};
    }
    tracker.present(learner.step() + 1, item.correct_action, !sorting::isMiscolored(item.type));
    auto decision = learner.perceive(item.values);
    if (!decision) {
      return Error{decision.error().code,
                   "object " + std::to_string(i + 1) + ": " + decision.error().message};
    }
    const bool wrong = decision->action != item.correct_action;
    const bool flip = !flipped.empty() && flipped[i] != 0;
    // A flipped reward is the graded one turned round: +1 and -1 trade places.
    const double given = rewardOf(item, decision->action);
    const std::uint64_t changes = learner.worldChanges();
    auto summary = learner.reward(*decision, flip ? -given : given);
    if (!summary) return summary.error();

    StepRecord step;
    step.step = i + 1;  // the run's own count, decision->step for a fresh learner
    step.type = item.type;
    step.decision = *decision;
    step.correct_action = item.correct_action;
    step.wrong = wrong;
    step.reward_flipped = flip;
    step.reward = flip ? -given : given;
    step.desired = tracker.desiredPartition();
    step.categories = learner.categoryCount();
    step.world_changed = learner.worldChanges() > changes;
    record.steps.push_back(std::move(step));
    classes.push_back(item.correct_action);
  }
  learner.setEventListener(nullptr);
  record.measures = computeMeasures(record.steps, classes);
  record.world_changes = learner.worldChanges() - changes_before;

  // Final categories with their member types, in order of first appearance of each type.
  std::vector<std::string> type_order;
  for (const StreamItem& item : stream.items) {
    if (std::find(type_order.begin(), type_order.end(), item.type) == type_order.end()) {
      type_order.push_back(item.type);
    }
  }
  for (CategoryId id : learner.categoryIds()) {
    const Category& category = *learner.findCategory(id);
    FinalCategory final_category;
    final_category.id = id;
    final_category.objects = category.objects;
    final_category.experiences = category.experiences;
    const auto members_it = tracker.members().find(id);
    for (const std::string& type : type_order) {
      std::int64_t count = 0;
      if (members_it != tracker.members().end()) {
        for (std::uint64_t step : members_it->second)
          count += stream.items[step - steps_before - 1].type == type;
      }
      if (count > 0) final_category.members.emplace_back(type, count);
    }
    record.categories.push_back(std::move(final_category));
  }
  record.weights.assign(learner.weights().begin(), learner.weights().end());
  return record;
}

}  // namespace hybridcat::eval
