#pragma once

#include <cstdint>
#include <random>

namespace hybridcat {

/// The one source of randomness. Every random choice in hybridcat draws from an Rng seeded by
/// the user, and the draws below are defined here (not by the standard library's
/// implementation-defined distributions), so a seed gives the same run on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  /// A uniform integer in [0, n); n must be positive. Rejection sampling, no modulo bias.
  std::uint64_t uniformIndex(std::uint64_t n);

  /// A uniform double in [0, 1) with 53 random bits.
  double uniform01();

  /// True with probability p (p <= 0 never, p >= 1 always, and no draw is spent for either).
  bool bernoulli(double p);

  /// A seed for an independent stream, e.g. one per run of an experiment.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream);

  bool operator==(const Rng&) const = default;

  /// The raw engine, for serialising the state (operator<< / operator>> of std::mt19937_64).
  std::mt19937_64& engine() { return engine_; }
  const std::mt19937_64& engine() const { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace hybridcat
