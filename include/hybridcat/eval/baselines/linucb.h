#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/eval/run_record.h"

namespace hybridcat::eval::baselines {

/// A linear contextual bandit (LinUCB, Li et al. 2010, "disjoint" form): per action a ridge
/// regression of the reward (+1 for the correct action, -1 otherwise, as the learner is
/// rewarded) on the object's feature values, and the action with the highest upper confidence
/// bound theta_a . x + alpha sqrt(x' A_a^-1 x) is taken; ties are drawn uniformly. The baseline
/// every sorting table measures beside the learner, on the same streams.
struct LinUcbOptions {
  double alpha = 0.25;  ///< width of the confidence bound, >= 0
  double ridge = 1.0;   ///< A_a starts as ridge * I, > 0

  bool operator==(const LinUcbOptions&) const = default;
};

class LinUcb {
 public:
  LinUcb(std::size_t dimensions, std::size_t actions, LinUcbOptions options, std::uint64_t seed);

  ActionId choose(std::span<const double> x);
  void update(std::span<const double> x, ActionId action, double reward);

 private:
  struct Arm {
    std::vector<double> inverse;  ///< A^-1, row-major, kept by Sherman-Morrison updates
    std::vector<double> b;        ///< sum of reward * x
  };
  std::size_t dimensions_;
  LinUcbOptions options_;
  Rng rng_;
  std::vector<Arm> arms_;
  std::vector<double> scratch_;
};

/// Runs a fresh LinUCB over a stream, rewarding as runStream() does, and returns its wrong
/// actions, the step of the last one and the steps; the category measures stay empty, as it
/// forms no categories. `seed` draws the ties; `wrong_at_step`, if given, gets one flag per step;
/// `flipped` flips rewards as in runStream().
Result<RunMeasures> runLinUcb(const ObjectStream& stream,
                              const LinUcbOptions& options,
                              std::uint64_t seed,
                              std::vector<char>* wrong_at_step = nullptr,
                              std::span<const char> flipped = {});

}  // namespace hybridcat::eval::baselines
