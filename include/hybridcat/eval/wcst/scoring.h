#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "hybridcat/eval/wcst/cards.h"

namespace hybridcat::eval::wcst {

/// One sort of a test, as the scorer sees it.
struct Trial {
  Card card;
  std::size_t pile = 0;
  Dimension rule = Dimension::Color;  ///< the rule in force for this card
  bool correct = false;
  std::size_t category = 0;  ///< categories completed before this card
};

/// The standard measures of one test (docs/wcst.md). Perseveration follows the Heaton rules;
/// `simple_perseverative_*` counts a response as perseverative when the previous category's
/// rule would have made it correct.
struct Score {
  std::size_t cards = 0;
  std::size_t categories_completed = 0;
  std::size_t errors = 0;
  /// Cards up to and including the one completing the first category; nullopt if none was.
  std::optional<std::size_t> trials_to_first_category;
  std::size_t failures_to_maintain_set = 0;
  std::size_t perseverative_responses = 0;
  std::size_t perseverative_errors = 0;
  std::size_t nonperseverative_errors = 0;
  std::size_t simple_perseverative_responses = 0;
  std::size_t simple_perseverative_errors = 0;
  bool completed = false;
  /// Per trial: 1 when scored perseverative by the Heaton rules.
  std::vector<std::uint8_t> perseverative;
};

/// Scores a test. `run_length` is the protocol's correct sorts in a row per category,
/// `categories` the number that completes the test; a failure to maintain set is a run of at
/// least `set_length` correct sorts (5 in the clinical test) broken by an error before the
/// category is completed.
Score scoreTest(const std::vector<Trial>& trials,
                std::size_t run_length,
                std::size_t categories,
                std::size_t set_length = 5);

}  // namespace hybridcat::eval::wcst
