#include "hybridcat/eval/sorting/rule_change.h"

#include <algorithm>
#include <charconv>
#include <vector>

namespace hybridcat::eval::sorting {

Result<RuleChange> parseRuleChange(std::string_view text, const ObjectStream& stream) {
  auto fail = [&](const std::string& what) {
    std::string message = "rule change '";
    message.append(text).append("': ").append(what);
    message.append(" (expected STEP:TYPE=ACTION,TYPE=ACTION,...)");
    return Error{ErrorCode::InvalidArgument, message};
  };
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return fail("no ':' after the step");
  RuleChange change;
  const std::string_view step = text.substr(0, colon);
  const auto [end, ec] = std::from_chars(step.data(), step.data() + step.size(), change.at_object);
  if (ec != std::errc{} || end != step.data() + step.size() || change.at_object == 0) {
    std::string what = "the step '";
    what.append(step).append("' is not a positive whole number");
    return fail(what);
  }
  std::string_view rest = text.substr(colon + 1);
  if (rest.empty()) return fail("no TYPE=ACTION after the step");
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view pair = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const std::size_t equals = pair.find('=');
    if (equals == std::string_view::npos) {
      std::string what = "'";
      what.append(pair).append("' has no '='");
      return fail(what);
    }
    const std::string type(pair.substr(0, equals));
    const bool known = std::any_of(stream.items.begin(), stream.items.end(),
                                   [&](const StreamItem& item) { return item.type == type; });
    if (!known) return fail("the stream holds no objects of type '" + type + "'");
    auto action = stream.actions.lookup(pair.substr(equals + 1));
    if (!action) return fail(action.error().message);
    for (const auto& [named, unused] : change.new_actions) {
      if (named == type) return fail("type '" + type + "' is named twice");
    }
    change.new_actions.emplace_back(type, *action);
  }
  return change;
}

std::string toString(const RuleChange& change, const ActionSet& actions) {
  std::string text = std::to_string(change.at_object) + ":";
  for (std::size_t i = 0; i < change.new_actions.size(); ++i) {
    text += (i ? "," : "") + change.new_actions[i].first + "=" +
            actions.name(change.new_actions[i].second);
  }
  return text;
}

ObjectStream withRuleChange(ObjectStream stream, const RuleChange& change) {
  for (std::size_t i = change.at_object == 0 ? 0 : change.at_object - 1; i < stream.items.size();
       ++i) {
    StreamItem& item = stream.items[i];
    for (const auto& [type, action] : change.new_actions) {
      if (item.type != type) continue;
      // Graded rewards move with the correct action: the second-best stays the one after it.
      if (!item.rewards.empty()) {
        const std::size_t n = item.rewards.size();
        std::vector<double> moved(n);
        for (std::size_t a = 0; a < n; ++a) {
          moved[(a + n - item.correct_action + action) % n] = item.rewards[a];
        }
        item.rewards = std::move(moved);
      }
      item.correct_action = action;
    }
  }
  return stream;
}

}  // namespace hybridcat::eval::sorting
