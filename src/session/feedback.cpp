#include "hybridcat/session/feedback.h"

#include <string>

namespace hybridcat::session {

Feedback feedbackFromCorrect(const knowledge::Decision& decision, ActionId correct) {
  return {decision.action == correct ? 1.0 : -1.0, correct};
}

Result<Feedback> parseFeedback(std::string_view word,
                               const knowledge::Decision& decision,
                               const ActionSet& actions) {
  if (auto action = actions.find(word)) return feedbackFromCorrect(decision, *action);
  auto reward = knowledge::parseRewardValue(word);
  if (reward) return Feedback{*reward, std::nullopt};
  // A number outside [-1, 1] says so; any other word gets the list of what is understood.
  if (reward.error().message.find("outside") != std::string::npos) return reward.error();
  std::string names;
  for (const std::string& name : actions.names()) {
    names.append(names.empty() ? "" : ", ").append(name);
  }
  std::string message = "unknown reward '";
  message.append(word)
      .append("' (use +, -, 0, a number in [-1, 1] or an action: ")
      .append(names)
      .append(")");
  return Error{ErrorCode::InvalidInput, message};
}

}  // namespace hybridcat::session
