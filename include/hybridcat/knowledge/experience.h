#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"

namespace hybridcat::knowledge {

/// A supervisor's reward for one action on one object (paper: Reward Processing).
enum class Reward : std::uint8_t { Positive, Negative, Neutral };

/// What a category has experienced with one action: nothing yet, or the kept reward.
enum class Experience : std::uint8_t { None, Positive, Negative, Neutral };

std::string_view toString(Reward reward);
std::string_view toString(Experience experience);
/// The canonical names (core/enum_names.h); parseReward() and parseExperience() also take
/// the synonyms a person types.
const EnumNames<Reward, 3>& enumNames(Reward);
const EnumNames<Experience, 4>& enumNames(Experience);

/// Accepts "+", "positive", "pos", "good", "yes"; "-", "negative", "neg", "bad", "no";
/// "0", "neutral", "none". Case-insensitive. Anything else is an error naming the word.
Result<Reward> parseReward(std::string_view word);
Result<Experience> parseExperience(std::string_view word);

/// A graded reward (docs/algorithm.md, D53): a number in [-1, 1], 1 the best a supervisor can
/// say, -1 the worst, 0 neutral. Accepts the words of parseReward() (+ is 1, - is -1, 0 is 0)
/// and numbers in [-1, 1] ("0.5", "-0.25", "+0.8"). Anything else is an error naming the word.
Result<double> parseRewardValue(std::string_view word);
/// The reward's sign: positive above 0, negative below, neutral at 0.
Reward signOf(double value);
/// 1 for a positive reward, -1 for a negative one, 0 for a neutral one.
double valueOf(Reward reward);
/// The word for 1, -1 and 0 ("positive", "negative", "neutral"), the shortest number that reads
/// back as the same double otherwise; parseRewardValue() reads both.
std::string formatRewardValue(double value);

inline Experience toExperience(Reward reward) {
  switch (reward) {
    case Reward::Positive:
      return Experience::Positive;
    case Reward::Negative:
      return Experience::Negative;
    case Reward::Neutral:
      return Experience::Neutral;
  }
  return Experience::None;
}

/// True for a positive against a negative experience, in either order.
inline bool contradicts(Experience a, Experience b) {
  return (a == Experience::Positive && b == Experience::Negative) ||
         (a == Experience::Negative && b == Experience::Positive);
}

}  // namespace hybridcat::knowledge
