#pragma once

#include <optional>
#include <string_view>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/experience.h"

namespace hybridcat::session {

/// A supervisor's answer to one decision: the reward in [-1, 1] (1 positive, -1 negative, 0
/// neutral; docs/algorithm.md, D53), and the right action when the answer named it.
struct Feedback {
  double reward = 0.0;
  std::optional<ActionId> correct_action;

  bool operator==(const Feedback&) const = default;
};

/// The feedback of the one action that is right: positive when the decision chose it.
Feedback feedbackFromCorrect(const knowledge::Decision& decision, ActionId correct);

/// Reads a supervisor's word: a reward (+, -, 0, positive, negative, neutral, good, bad, ...,
/// or a number in [-1, 1]: knowledge::parseRewardValue) or the name of the right action. An
/// unknown word is an error that lists what is understood.
Result<Feedback> parseFeedback(std::string_view word,
                               const knowledge::Decision& decision,
                               const ActionSet& actions);

}  // namespace hybridcat::session
