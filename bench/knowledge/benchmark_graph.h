#pragma once

// What the benchmarks of learning steps share: a graph of N categories to step on.

#include <unistd.h>

#include <fstream>
#include <functional>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"

namespace hybridcat::bench {

// Three features of four characteristics (like the card sorting test), uncertain values.
inline Schema benchmarkSchema() {
  return Schema::create({{"a", {"p", "q", "r", "s"}},
                         {"b", {"p", "q", "r", "s"}},
                         {"c", {"p", "q", "r", "s"}}})
      .value();
}

inline std::vector<double> randomObject(Rng& rng) {
  std::vector<double> values(12);
  for (std::size_t f = 0; f < 3; ++f) {
    double sum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) sum += values[4 * f + i] = rng.uniform01();
    for (std::size_t i = 0; i < 4; ++i) values[4 * f + i] /= sum;
  }
  return values;
}

// The process's resident memory in MiB, from /proc (0 where it cannot be read).
inline double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// A fresh learner of the benchmarks' schema and four actions; every object will be its own
// category (theta_mc = 1).
inline knowledge::Learner benchmarkLearner(knowledge::LearnerOptions options) {
  options.theta_mc = 1.0;
  return knowledge::Learner::create(benchmarkSchema(),
                                    ActionSet::create({"w", "x", "y", "z"}).value(), options, 1)
      .value();
}

// Grows `learner` until its graph holds `categories` categories, every object rewarded
// positively; `objects` receives the objects, to be shown again, and `after_step` (when set)
// sees every step.
inline void growTo(knowledge::Learner& learner,
                   std::size_t categories,
                   std::vector<std::vector<double>>& objects,
                   const std::function<void(const knowledge::Decision&)>& after_step = {}) {
  Rng rng(2);
  while (learner.categoryCount() < categories) {
    objects.push_back(randomObject(rng));
    const knowledge::Decision decision = learner.perceive(objects.back()).value();
    (void)learner.reward(decision, knowledge::Reward::Positive).value();
    if (after_step) after_step(decision);
  }
}

// A learner whose graph holds `categories` categories, each object its own.
inline knowledge::Learner learnerWithCategories(std::size_t categories,
                                                knowledge::LearnerOptions options,
                                                std::vector<std::vector<double>>& objects) {
  knowledge::Learner learner = benchmarkLearner(options);
  growTo(learner, categories, objects);
  return learner;
}

}  // namespace hybridcat::bench
