#pragma once

#include <vector>

#include "hybridcat/knowledge/learner.h"

namespace hybridcat::knowledge::testing {

/// Everything observable about a learner's knowledge, for before/after comparisons.
struct LearnerSnapshot {
  std::uint64_t step = 0;
  std::vector<Category> categories;
  std::vector<double> weights;
  std::vector<double> similarities;

  bool operator==(const LearnerSnapshot&) const = default;
};

inline LearnerSnapshot snapshot(const Learner& learner) {
  LearnerSnapshot s;
  s.step = learner.step();
  for (CategoryId id : learner.categoryIds()) s.categories.push_back(*learner.findCategory(id));
  s.weights.assign(learner.weights().begin(), learner.weights().end());
  s.similarities = learner.similarityMatrix();
  return s;
}

}  // namespace hybridcat::knowledge::testing
