// Heaton-style perseveration scoring; docs/wcst.md states the rules with worked examples.

#include "hybridcat/eval/wcst/scoring.h"

#include <algorithm>

namespace hybridcat::eval::wcst {
namespace {

bool unambiguous(const std::vector<Dimension>& matches) { return matches.size() == 1; }

bool matches(const std::vector<Dimension>& dims, Dimension d) {
  return std::find(dims.begin(), dims.end(), d) != dims.end();
}

}  // namespace

Score scoreTest(const std::vector<Trial>& trials,
                std::size_t run_length,
                std::size_t categories,
                std::size_t set_length) {
  Score score;
  score.cards = trials.size();
  score.perseverative.assign(trials.size(), 0);

  // Categories, errors, failures to maintain set: replay the run counter.
  std::size_t in_a_row = 0;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    if (!trials[t].correct) {
      ++score.errors;
      if (in_a_row >= set_length) ++score.failures_to_maintain_set;
      in_a_row = 0;
      continue;
    }
    if (++in_a_row == run_length) {
      in_a_row = 0;
      if (++score.categories_completed == 1) score.trials_to_first_category = t + 1;
    }
  }
  score.completed = score.categories_completed >= categories;

  // Pass 1: the perseverated-to principle in force at each trial, and unambiguous responses.
  std::vector<std::optional<Dimension>> principle(trials.size());
  std::vector<std::vector<Dimension>> matched(trials.size());
  std::optional<Dimension> pp;
  // Three unambiguous errors in a row to one new principle switch to it; -1: no streak.
  int streak_dimension = -1;
  std::vector<std::size_t> streak;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const Trial& trial = trials[t];
    if (t > 0 && trial.category != trials[t - 1].category) {
      pp = trials[t - 1].rule;  // the principle of the category just completed
      streak.clear();
      streak_dimension = -1;
    }
    matched[t] = matchingDimensions(trial.card, trial.pile);
    const bool unambiguous_error = !trial.correct && unambiguous(matched[t]);
    if (unambiguous_error && !pp && trial.category == 0) {
      pp = matched[t].front();  // the first unambiguous error of the first category sets it
      principle[t] = pp;
      continue;  // and is not itself perseverative
    }
    if (unambiguous_error && pp && matched[t].front() != *pp) {
      const int dimension = static_cast<int>(matched[t].front());
      if (streak_dimension != dimension) {
        streak_dimension = dimension;
        streak.clear();
      }
      streak.push_back(t);
      if (streak.size() == 3) {
        pp = static_cast<Dimension>(streak_dimension);
        principle[streak[1]] = pp;
        principle[streak[2]] = pp;
        score.perseverative[streak[1]] = 1;
        score.perseverative[streak[2]] = 1;
        streak.clear();
        streak_dimension = -1;
        continue;
      }
    } else {
      streak.clear();
      streak_dimension = -1;
    }
    principle[t] = pp;
    if (pp && unambiguous(matched[t]) && matched[t].front() == *pp) {
      score.perseverative[t] = 1;
    }
  }

  // Pass 2, the sandwich rule: an ambiguous response that matches the principle is
  // perseverative when the nearest unambiguous responses before and after it, under the same
  // principle and in the same category, are both perseverative.
  auto neighbour_perseverative = [&](std::size_t t, int direction) {
    for (long s = static_cast<long>(t) + direction; s >= 0 && s < static_cast<long>(trials.size());
         s += direction) {
      const auto i = static_cast<std::size_t>(s);
      if (trials[i].category != trials[t].category || principle[i] != principle[t]) return false;
      if (unambiguous(matched[i])) return score.perseverative[i] != 0;
    }
    return false;
  };
  for (std::size_t t = 0; t < trials.size(); ++t) {
    if (!principle[t] || matched[t].size() < 2 || !matches(matched[t], *principle[t])) continue;
    if (neighbour_perseverative(t, -1) && neighbour_perseverative(t, +1)) {
      score.perseverative[t] = 1;
    }
  }

  for (std::size_t t = 0; t < trials.size(); ++t) {
    if (score.perseverative[t]) {
      ++score.perseverative_responses;
      score.perseverative_errors += !trials[t].correct;
    }
    if (trials[t].category > 0) {
      // The simple count: would the previous category's rule have made it correct?
      const Dimension previous = static_cast<Dimension>(
          (static_cast<std::size_t>(trials[t].rule) + kDimensionCount - 1) % kDimensionCount);
      if (correctPile(trials[t].card, previous) == trials[t].pile) {
        ++score.simple_perseverative_responses;
        score.simple_perseverative_errors += !trials[t].correct;
      }
    }
  }
  score.nonperseverative_errors = score.errors - score.perseverative_errors;
  return score;
}

}  // namespace hybridcat::eval::wcst
