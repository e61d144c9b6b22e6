#include "hybridcat/eval/baselines/linucb.h"

#include <cmath>
#include <limits>
#include <string>

namespace hybridcat::eval::baselines {

LinUcb::LinUcb(std::size_t dimensions,
               std::size_t actions,
               LinUcbOptions options,
               std::uint64_t seed)
    : dimensions_(dimensions), options_(options), rng_(seed), scratch_(dimensions, 0.0) {
  Arm arm{std::vector<double>(dimensions * dimensions, 0.0), std::vector<double>(dimensions, 0.0)};
  for (std::size_t i = 0; i < dimensions; ++i)
    arm.inverse[i * dimensions + i] = 1.0 / options.ridge;
  arms_.assign(actions, arm);
}

ActionId LinUcb::choose(std::span<const double> x) {
  const std::size_t n = dimensions_;
  double best = -std::numeric_limits<double>::infinity();
  std::size_t ties = 0;
  ActionId chosen = 0;
  for (ActionId a = 0; a < arms_.size(); ++a) {
    const Arm& arm = arms_[a];
    double mean = 0.0, spread = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double row = 0.0, theta_i = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        row += arm.inverse[i * n + j] * x[j];
        theta_i += arm.inverse[i * n + j] * arm.b[j];
      }
      spread += x[i] * row;
      mean += theta_i * x[i];
    }
    const double bound = mean + options_.alpha * std::sqrt(std::max(spread, 0.0));
    // Equal bounds (as at the start) are broken uniformly, by reservoir sampling.
    if (bound > best + 1e-12) {
      best = bound;
      chosen = a;
      ties = 1;
    } else if (std::abs(bound - best) <= 1e-12 && rng_.uniformIndex(++ties) == 0) {
      chosen = a;
    }
  }
  return chosen;
}

void LinUcb::update(std::span<const double> x, ActionId action, double reward) {
  Arm& arm = arms_[action];
  const std::size_t n = dimensions_;
  // Sherman-Morrison: (A + x x')^-1 = A^-1 - (A^-1 x)(x' A^-1) / (1 + x' A^-1 x).
  double denominator = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    double row = 0.0;
    for (std::size_t j = 0; j < n; ++j) row += arm.inverse[i * n + j] * x[j];
    scratch_[i] = row;
    denominator += x[i] * row;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      arm.inverse[i * n + j] -= scratch_[i] * scratch_[j] / denominator;
    }
    arm.b[i] += reward * x[i];
  }
}

Result<RunMeasures> runLinUcb(const ObjectStream& stream,
                              const LinUcbOptions& options,
                              std::uint64_t seed,
                              std::vector<char>* wrong_at_step,
                              std::span<const char> flipped) {
  if (!flipped.empty() && flipped.size() != stream.items.size()) {
    return Error{ErrorCode::InvalidArgument, "linucb: " + std::to_string(flipped.size()) +
                                                 " reward flags for " +
                                                 std::to_string(stream.items.size()) + " objects"};
  }
  if (!(options.alpha >= 0.0) || !std::isfinite(options.alpha)) {
    return Error{ErrorCode::InvalidArgument, "linucb: alpha must be a finite number >= 0"};
  }
  if (!(options.ridge > 0.0) || !std::isfinite(options.ridge)) {
    return Error{ErrorCode::InvalidArgument, "linucb: ridge must be a finite number > 0"};
  }
  LinUcb bandit(stream.schema.valueCount(), stream.actions.size(), options, seed);
  RunMeasures measures;
  if (wrong_at_step) wrong_at_step->clear();
  for (std::size_t i = 0; i < stream.items.size(); ++i) {
    const StreamItem& item = stream.items[i];
    if (item.values.size() != stream.schema.valueCount()) {
      return Error{ErrorCode::InvalidInput,
                   "object " + std::to_string(i + 1) + ": " + std::to_string(item.values.size()) +
                       " values, the schema has " + std::to_string(stream.schema.valueCount())};
    }
    const ActionId action = bandit.choose(item.values);
    const bool wrong = action != item.correct_action;
    const bool flip = !flipped.empty() && flipped[i] != 0;
    const double given = rewardOf(item, action);
    bandit.update(item.values, action, flip ? -given : given);
    ++measures.steps;
    if (wrong) {
      ++measures.wrong_actions;
      measures.last_wrong_step = i + 1;
    }
    if (wrong_at_step) wrong_at_step->push_back(wrong ? 1 : 0);
  }
  return measures;
}

}  // namespace hybridcat::eval::baselines
