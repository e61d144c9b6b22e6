#include "hybridcat/session/feedback.h"

#include <string>

namespace hybridcat::session {

Feedback feedbackFromCorrect(const knowledge::Decision& decision, ActionId correct) {
  return {decision.action == correct ? knowledge::Reward::Positive : knowledge::Reward::Negative,
          correct};
}

Result<Feedback> parseFeedback(std::string_view word,
                               const knowledge::Decision& decision,
                               const ActionSet& actions) {
  if (auto reward = knowledge::parseReward(word)) return Feedback{*reward, std::nullopt};
  if (auto action = actions.find(word)) return feedbackFromCorrect(decision, *action);
  std::string names;
  for (const std::string& name : actions.names()) {
    names.append(names.empty() ? "" : ", ").append(name);
  }
  std::string message = "unknown reward '";
  message.append(word).append("' (use +, -, 0 or an action: ").append(names).append(")");
  return Error{ErrorCode::InvalidInput, message};
}

}  // namespace hybridcat::session
