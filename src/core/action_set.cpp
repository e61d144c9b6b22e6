#include "hybridcat/core/action_set.h"

#include <set>

#include "name_rules.h"

namespace hybridcat {

Result<ActionSet> ActionSet::create(std::vector<std::string> names) {
  if (names.empty()) return Error{ErrorCode::InvalidArgument, "actions: none given"};
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (auto problem = detail::nameProblem(name, false); !problem.empty()) {
      return Error{ErrorCode::InvalidArgument, "action name '" + name + "' " + problem};
    }
    if (!seen.insert(name).second) {
      return Error{ErrorCode::InvalidArgument, "action '" + name + "' given twice"};
    }
  }
  ActionSet set;
  set.names_ = std::move(names);
  return set;
}

ActionSet ActionSet::sortingScenario() {
  return create({"toy-box", "fruit-basket", "rubbish-bin"}).value();
}

std::optional<ActionId> ActionSet::find(std::string_view name) const {
  for (ActionId id = 0; id < names_.size(); ++id) {
    if (names_[id] == name) return id;
  }
  return std::nullopt;
}

Result<ActionId> ActionSet::lookup(std::string_view name) const {
  if (auto id = find(name)) return *id;
  std::string known;
  for (const std::string& n : names_) known += (known.empty() ? "" : ", ") + n;
  return Error{ErrorCode::InvalidInput,
               "unknown action '" + std::string(name) + "' (known: " + known + ")"};
}

}  // namespace hybridcat
