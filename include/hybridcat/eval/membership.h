#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "hybridcat/knowledge/decision.h"

namespace hybridcat::eval {

/// Follows which category holds each presented object, from the learner's structural events
/// alone, and tells whether the partition of the objects so far by category equals their
/// partition by desired class.
class MembershipTracker {
 public:
  /// Registers the object of the current step with its desired class (any small integer;
  /// for streams, the correct action). Call before the step's events. An object that does not
  /// `count` (one perception saw in a wrong color) is followed but left out of the partition:
  /// no category of what it was seen as is wrong for holding it.
  void present(std::uint64_t step, std::size_t desired_class, bool count = true);

  /// Applies one event of the learner (Created, Assigned, Split, Merged, Removed).
  void apply(const knowledge::Event& event);

  /// True when every category holds objects of one desired class only and every desired class
  /// seen so far lies in one category.
  bool desiredPartition() const;

  /// The category holding the object presented at `step`.
  knowledge::CategoryId categoryOf(std::uint64_t step) const;

  /// Steps of the objects each category holds.
  const std::map<knowledge::CategoryId, std::vector<std::uint64_t>>& members() const {
    return members_;
  }

 private:
  std::map<knowledge::CategoryId, std::vector<std::uint64_t>> members_;
  std::map<std::uint64_t, std::size_t> class_of_step_;  // of the steps that count
  std::map<std::uint64_t, knowledge::CategoryId> category_of_step_;
  std::uint64_t current_step_ = 0;
};

}  // namespace hybridcat::eval
