#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"

namespace hybridcat {

/// One object of a stream: its feature values, optionally its type, and the one action that
/// a supervisor rewards positively (every other action is rewarded negatively).
struct StreamItem {
  std::vector<double> values;
  std::string type;  ///< e.g. "red-apple"; empty when the stream names no types
  ActionId correct_action = 0;
  /// In a random order (shuffled()), the object comes no earlier than this 0-based position:
  /// a type that first appears late. Not part of the CSV format.
  std::size_t first_position = 0;

  bool operator==(const StreamItem&) const = default;
};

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
