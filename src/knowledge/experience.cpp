#include "hybridcat/knowledge/experience.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace hybridcat::knowledge {

namespace {

constexpr EnumNames<Reward, 3> kRewardNames{"reward",
                                            {{{Reward::Positive, "positive"},
                                              {Reward::Negative, "negative"},
                                              {Reward::Neutral, "neutral"}}}};

constexpr EnumNames<Experience, 4> kExperienceNames{"experience",
                                                    {{{Experience::None, "none"},
                                                      {Experience::Positive, "positive"},
                                                      {Experience::Negative, "negative"},
                                                      {Experience::Neutral, "neutral"}}}};

}  // namespace

const EnumNames<Reward, 3>& enumNames(Reward) { return kRewardNames; }
const EnumNames<Experience, 4>& enumNames(Experience) { return kExperienceNames; }

std::string_view toString(Reward reward) { return kRewardNames.name(reward); }
std::string_view toString(Experience experience) { return kExperienceNames.name(experience); }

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
