#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/knowledge/category.h"
#include "hybridcat/knowledge/decision.h"

namespace hybridcat::eval {

/// Where a wrong action came from, read off the rule that chose it.
enum class WrongCause : std::uint8_t {
  FirstGuess,     ///< a new category with no usable analogy: a random untried action
  Retry,          ///< a known category whose earlier actions failed: another random one
  Analogy,        ///< borrowed from a similar category that turned out to differ
  OwnExperience,  ///< the category's own positive action: it holds objects of another class
                  ///< (a wrong merge, or an object that fitted the wrong category)
  Exploration,    ///< a random action drawn with probability rho_ra
};
inline constexpr std::size_t kWrongCauseCount = 5;
std::string_view toString(WrongCause cause);
/// The names of its values (core/enum_names.h): fromString<WrongCause>(name) parses one.
const EnumNames<WrongCause, kWrongCauseCount>& enumNames(WrongCause);
WrongCause wrongCause(const knowledge::Decision& decision);

/// One learning step of a run.
struct StepRecord {
  std::uint64_t step = 0;
  std::string type;
  knowledge::Decision decision;
  ActionId correct_action = 0;
  bool wrong = false;           ///< not the correct action (rewarded negatively unless flipped)
  bool reward_flipped = false;  ///< the supervisor gave the other reward (flippedRewards())
  double reward = 0.0;          ///< the reward the learner heard, in [-1, 1]
  bool desired = false;         ///< after the step, the objects so far form the desired partition
  std::size_t categories = 0;   ///< categories after the step
  bool world_changed = false;   ///< the learner took the step's reward for a change of the rules
};

/// A category at the end of a run, with what it holds.
struct FinalCategory {
  knowledge::CategoryId id = knowledge::kNoCategory;
  std::int64_t objects = 0;
  /// Member count per object type, types in order of first appearance in the stream.
  std::vector<std::pair<std::string, std::int64_t>> members;
  std::vector<knowledge::Experience> experiences;
};

/// The measures of one run (issue-level definitions in docs/results.md).
struct RunMeasures {
  /// First step from which, to the end of the run, the objects presented so far are
  /// partitioned by category exactly as by desired class, and not before lower_bound (the
  /// desired categories exist only once every class has been shown); nullopt when the run
  /// does not end in the desired partition.
  std::optional<std::uint64_t> steps_to_desired;
  /// First step by which an object of every desired class (of the stream) has been presented.
  std::uint64_t lower_bound = 0;
  bool reached = false;
  std::uint64_t wrong_actions = 0;
  /// Step of the last wrong action, 0 when there was none.
  std::uint64_t last_wrong_step = 0;
  /// Wrong actions by cause (index: WrongCause).
  std::array<std::uint64_t, kWrongCauseCount> wrong_by_cause{};
  std::uint64_t steps = 0;
};

/// How a run fared around a change of the supervisor's rules (RuleChange).
struct ChangeMeasures {
  std::uint64_t wrong_before = 0;  ///< wrong actions before the changed object
  std::uint64_t wrong_after = 0;   ///< from it on
  /// Objects from the change to the last wrong action after it (1 if that was the first
  /// changed object itself), 0 without one: how long the learner took to be stable again.
  std::uint64_t objects_to_stable = 0;

  bool operator==(const ChangeMeasures&) const = default;
};

/// The measures around a change at object `at_object` (1-based) of a run whose step i
/// (0-based) was wrong when wrong_at_step[i] is nonzero.
ChangeMeasures changeMeasures(const std::vector<char>& wrong_at_step, std::size_t at_object);

/// A whole run: its steps, measures and the final knowledge.
struct RunRecord {
  std::uint64_t seed = 0;
  std::vector<StepRecord> steps;
  RunMeasures measures;
  /// The LinUCB baseline on the same stream (eval/linucb.h), when it was run.
  std::optional<RunMeasures> baseline;
  /// With a rule change: the learner's and the baseline's measures around it.
  std::optional<ChangeMeasures> change;
  std::optional<ChangeMeasures> baseline_change;
  std::vector<FinalCategory> categories;
  std::vector<double> weights;
  /// Changes of the rules the learner noticed during the run (its world-changed events): at a
  /// rule change at least one is right, in a stationary world every one is a false alarm.
  std::uint64_t world_changes = 0;
  /// When the stream holds miscolored objects (sorting::isMiscolored()): the final categories
  /// that hold nothing else.
  std::optional<std::size_t> miscolored_categories;
};

/// Computes the measures from per-step records (desired flags, wrong flags) and the desired
/// class of each step's object.
RunMeasures computeMeasures(const std::vector<StepRecord>& steps,
                            const std::vector<std::size_t>& desired_class_of_step);

}  // namespace hybridcat::eval
