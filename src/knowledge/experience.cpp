#include "hybridcat/knowledge/experience.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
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

Result<double> parseRewardValue(std::string_view word) {
  if (auto reward = parseReward(word)) return valueOf(*reward);
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);  // from_chars takes no +
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ec != std::errc() || ptr != end || digits.empty()) {
    return Error{ErrorCode::InvalidInput, "unknown reward '" + std::string(word) +
                                              "' (use +, - or 0, positive, negative, neutral, "
                                              "or a number in [-1, 1])"};
  }
  if (!(value >= -1.0 && value <= 1.0)) {
    return Error{ErrorCode::InvalidInput, "reward '" + std::string(word) + "' is outside [-1, 1]"};
  }
  return value;
}

Reward signOf(double value) {
  if (value > 0.0) return Reward::Positive;
  if (value < 0.0) return Reward::Negative;
  return Reward::Neutral;
}

double valueOf(Reward reward) {
  switch (reward) {
    case Reward::Positive:
      return 1.0;
    case Reward::Negative:
      return -1.0;
    case Reward::Neutral:
      return 0.0;
  }
  return 0.0;
}

std::string formatRewardValue(double value) {
  if (value == 1.0 || value == -1.0 || value == 0.0) {
    return std::string(toString(signOf(value)));
  }
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

}  // namespace hybridcat::knowledge
