#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"

namespace hybridcat {

/// One object of a stream: its feature values, optionally its type, and the one action that
/// a supervisor rewards best (+1; every other action -1, unless `rewards` grades them).
struct StreamItem {
  std::vector<double> values;
  std::string type;  ///< e.g. "red-apple"; empty when the stream names no types
  ActionId correct_action = 0;
  /// Graded rewards (docs/algorithm.md, D53): empty, or one per action in [-1, 1], the
  /// correct action's the largest. rewardOf() reads them.
  std::vector<double> rewards{};
  /// In a random order (shuffled()), the object comes no earlier than this 0-based position:
  /// a type that first appears late. Not part of the CSV format.
  std::size_t first_position = 0;

  bool operator==(const StreamItem&) const = default;
};

/// What the supervisor gives for `action` on the item: its graded reward, else +1 for the
/// correct action and -1 for any other.
inline double rewardOf(const StreamItem& item, ActionId action) {
  if (action < item.rewards.size()) return item.rewards[action];
  return action == item.correct_action ? 1.0 : -1.0;
}

/// A sequence of objects presented to a learner, with the schema and actions it uses. The
/// desired categories of a stream are its objects grouped by correct action: for the sorting
/// scenario exactly the paper's {red, green apples}, {brown apples}, {blocks}.
struct ObjectStream {
  Schema schema;
  ActionSet actions;
  std::vector<StreamItem> items;

  bool operator==(const ObjectStream&) const = default;
};

}  // namespace hybridcat
