#include "hybridcat/eval/membership.h"

#include <algorithm>
#include <optional>
#include <set>

namespace hybridcat::eval {

using knowledge::Event;

void MembershipTracker::present(std::uint64_t step, std::size_t desired_class, bool count) {
  current_step_ = step;
  if (count) class_of_step_[step] = desired_class;
}

void MembershipTracker::apply(const Event& event) {
  switch (event.kind) {
    case Event::Kind::Created:
    case Event::Kind::Assigned:
      members_[event.category].push_back(current_step_);
      category_of_step_[current_step_] = event.category;
      break;
    case Event::Kind::Split: {
      auto& from = members_[event.other];
      from.erase(std::remove(from.begin(), from.end(), current_step_), from.end());
      if (from.empty()) members_.erase(event.other);
      members_[event.category].push_back(current_step_);
      category_of_step_[current_step_] = event.category;
      break;
    }
    case Event::Kind::Merged: {
      auto moved = members_[event.other];
      members_.erase(event.other);
      auto& into = members_[event.category];
      for (std::uint64_t step : moved) {
        into.push_back(step);
        category_of_step_[step] = event.category;
      }
      break;
    }
    case Event::Kind::Removed:
      members_.erase(event.category);
      break;
    case Event::Kind::WeightsAdapted:
    case Event::Kind::WorldChanged:
    case Event::Kind::Relearned:
    case Event::Kind::Doubted:
    case Event::Kind::Faded:  // the Removed event that follows takes its members
      break;
  }
}

bool MembershipTracker::desiredPartition() const {
  std::set<std::size_t> classes_seen;
  for (const auto& [category, steps] : members_) {
    std::optional<std::size_t> cls;
    for (std::uint64_t step : steps) {
      const auto counted = class_of_step_.find(step);
      if (counted == class_of_step_.end()) continue;
      if (cls && counted->second != *cls) return false;  // a mixed category
      cls = counted->second;
    }
    if (cls && !classes_seen.insert(*cls).second) return false;  // a class in two categories
  }
  return true;
}

knowledge::CategoryId MembershipTracker::categoryOf(std::uint64_t step) const {
  auto it = category_of_step_.find(step);
  return it == category_of_step_.end() ? knowledge::kNoCategory : it->second;
}

}  // namespace hybridcat::eval
