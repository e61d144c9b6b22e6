#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat {

/// Index of an action in its ActionSet.
using ActionId = std::size_t;

/// The actions the agent can take, e.g. toy-box, fruit-basket, rubbish-bin. Fixed for the
/// life of a learner.
class ActionSet {
 public:
  /// Names must be non-empty, unique and free of ',' and white space.
  static Result<ActionSet> create(std::vector<std::string> names);

  /// toy-box, fruit-basket, rubbish-bin: the paper's example scenario.
  static ActionSet sortingScenario();

  std::size_t size() const { return names_.size(); }
  const std::string& name(ActionId id) const { return names_.at(id); }
  const std::vector<std::string>& names() const { return names_; }
  std::optional<ActionId> find(std::string_view name) const;
  /// Like find, with an error naming the unknown action and listing the known ones.
  Result<ActionId> lookup(std::string_view name) const;

  bool operator==(const ActionSet&) const = default;

 private:
  std::vector<std::string> names_;
};

}  // namespace hybridcat
