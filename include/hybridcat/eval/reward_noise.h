#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "hybridcat/core/error.h"

namespace hybridcat::eval {

/// An inconsistent supervisor: per step, 1 where the reward is given the wrong way round (a
/// right action rewarded negatively, a wrong one positively), each step with probability
/// `rate` in [0, 1], drawn from `seed`. A learner and the baseline run on the same order hear
/// the same supervisor, so they get the same flags.
std::vector<char> flippedRewards(std::size_t steps, double rate, std::uint64_t seed);

/// An error naming `name` unless `rate` is a share of rewards, in [0, 1].
std::optional<Error> checkFlipRate(double rate, const char* name);

}  // namespace hybridcat::eval
