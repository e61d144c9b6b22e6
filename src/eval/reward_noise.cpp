#include "hybridcat/eval/reward_noise.h"

#include <cmath>
#include <string>

#include "hybridcat/core/format.h"
#include "hybridcat/core/rng.h"

namespace hybridcat::eval {

std::vector<char> flippedRewards(std::size_t steps, double rate, std::uint64_t seed) {
  std::vector<char> flipped(steps, 0);
  if (rate <= 0.0) return flipped;
  Rng rng(seed);
  for (char& flag : flipped) flag = rng.bernoulli(rate) ? 1 : 0;
  return flipped;
}

std::optional<Error> checkFlipRate(double rate, const char* name) {
  if (std::isfinite(rate) && rate >= 0.0 && rate <= 1.0) return std::nullopt;
  return Error{ErrorCode::InvalidArgument,
               std::string(name) + ": the share of flipped rewards must be in [0, 1], not " +
                   formatNumber(rate, 3)};
}

}  // namespace hybridcat::eval
