#include "hybridcat/knowledge/experience.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace hybridcat::knowledge {

std::string_view toString(Reward reward) {
  switch (reward) {
    case Reward::Positive:
      return "positive";
    case Reward::Negative:
      return "negative";
    case Reward::Neutral:
      return "neutral";
  }
  return "?";
}

std::string_view toString(Experience experience) {
  switch (experience) {
    case Experience::None:
      return "none";
    case Experience::Positive:
      return "positive";
    case Experience::Negative:
      return "negative";
    case Experience::Neutral:
      return "neutral";
  }
  return "?";
}

Result<Reward> parseReward(std::string_view word) {
  std::string w(word);
  std::transform(w.begin(), w.end(), w.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (w == "+" || w == "positive" || w == "pos" || w == "good" || w == "yes") {
    return Reward::Positive;
  }
  if (w == "-" || w == "negative" || w == "neg" || w == "bad" || w == "no") {
    return Reward::Negative;
  }
  if (w == "0" || w == "neutral" || w == "none") return Reward::Neutral;
  return Error{ErrorCode::InvalidInput, "unknown reward '" + std::string(word) +
                                            "' (use +, - or 0, or positive, "
                                            "negative, neutral)"};
}

Result<Experience> parseExperience(std::string_view word) {
  if (word == "none") return Experience::None;
  auto reward = parseReward(word);
  if (!reward) return reward.error();
  return toExperience(*reward);
}

}  // namespace hybridcat::knowledge
