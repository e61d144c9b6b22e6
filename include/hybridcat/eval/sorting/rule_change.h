#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"

namespace hybridcat::eval::sorting {

/// The supervisor changes its rules partway through a stream: from object `at_object` (1-based)
/// on, every object of a named type is rewarded for another action.
struct RuleChange {
  std::size_t at_object = 0;
  /// (type, its new correct action); types not named keep theirs.
  std::vector<std::pair<std::string, ActionId>> new_actions;

  bool operator==(const RuleChange&) const = default;
};

/// Parses "STEP:TYPE=ACTION,TYPE=ACTION,..." (e.g. "75:red-apple=rubbish-bin") against the
/// stream's actions and types; the error names the part at fault.
Result<RuleChange> parseRuleChange(std::string_view text, const ObjectStream& stream);

/// "75:red-apple=rubbish-bin,..." again.
std::string toString(const RuleChange& change, const ActionSet& actions);

/// The stream with the change applied to the objects from change.at_object on.
ObjectStream withRuleChange(ObjectStream stream, const RuleChange& change);

}  // namespace hybridcat::eval::sorting
