#include "hybridcat/session/feedback.h"

#include <cctype>
#include <string>

namespace hybridcat::session {

Feedback feedbackFromCorrect(const knowledge::Decision& decision, ActionId correct) {
  return {decision.action == correct ? 1.0 : -1.0, correct};
}

Result<Feedback> parseFeedback(std::string_view word,
                               const knowledge::Decision& decision,
                               const ActionSet& actions) {
  // The reward words first, as before graded rewards; then an action's name; then a number.
  if (auto reward = knowledge::parseReward(word)) {
    return Feedback{knowledge::valueOf(*reward), std::nullopt};
  }
  if (auto action = actions.find(word)) return feedbackFromCorrect(decision, *action);
  auto reward = knowledge::parseRewardValue(word);
  if (reward) return Feedback{*reward, std::nullopt};
  // What looks like a number is told what is wrong with it; any other word gets the list of
  // what is understood.
  const bool numeric = !word.empty() && (std::isdigit(static_cast<unsigned char>(word[0])) ||
                                         word[0] == '+' || word[0] == '-' || word[0] == '.');
  if (numeric) return reward.error();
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
