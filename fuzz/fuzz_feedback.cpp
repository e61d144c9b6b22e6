// A supervisor's words (session's prompt, the API's reward, the Python module's answer): any
// text is a reward, an action's name or an error.

#include "fuzz_input.h"
#include "hybridcat/session/feedback.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hybridcat;
  static const ActionSet actions = ActionSet::sortingScenario();
  const std::string word(fuzz::asText(data, size));
  (void)knowledge::parseReward(word);
  (void)knowledge::parseExperience(word);
  // A graded reward is in [-1, 1], and its text reads back as the same number.
  if (const auto value = knowledge::parseRewardValue(word)) {
    if (!(*value >= -1.0 && *value <= 1.0)) __builtin_trap();
    if (knowledge::parseRewardValue(knowledge::formatRewardValue(*value)).value() != *value) {
      __builtin_trap();
    }
  }
  knowledge::Decision decision;
  (void)session::parseFeedback(word, decision, actions);
  return 0;
}
