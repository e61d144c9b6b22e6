#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/eval/wcst/cards.h"

namespace hybridcat::eval::wcst {

/// How a test is administered.
struct Protocol {
  /// The deck of one pass: 60 cards (the paper, Berg's test) or 64 (each clinical pack).
  bool without_key_cards = true;
  /// Passes through the deck: 0 reshuffles and deals again without limit (the paper: "If this
  /// has not been accomplished after 60 cards, the cards are mixed and given back"); the
  /// standard test deals two packs, 128 cards.
  std::size_t passes = 0;
  /// Correct sorts in a row that complete a category and change the rule.
  std::size_t run_length = 5;
  /// Categories after which the test ends (completed).
  std::size_t categories = 9;
  /// Cards after which a test that never completes is ended.
  std::size_t card_cap = 1000;

  /// Berg's test as the paper describes it: 60 cards reshuffled for every pass, rule cycle
  /// color, form, number, five in a row, nine categories, capped at card_cap cards.
  static Protocol paper();
  /// The 128-card clinical version: two 64-card packs, ten in a row, six categories.
  static Protocol standard();
  static Result<Protocol> byName(std::string_view name);

  std::size_t maxCards() const;
  std::optional<Error> validate() const;
};

/// Deals cards and keeps the hidden rule, as the examiner does. The rule cycles color, form,
/// number, color, ...; each pass is a fresh shuffle of the deck.
class Examiner {
 public:
  Examiner(const Protocol& protocol, std::uint64_t seed);

  /// True while the test goes on: categories left to complete and cards left to deal.
  bool running() const;
  /// The next card; only while running().
  const Card& nextCard();
  /// Scores a sort of the current card: true when correct under the current rule. Completes a
  /// category (and changes the rule) after run_length correct sorts in a row.
  bool sort(std::size_t pile);

  Dimension rule() const { return rule_; }
  std::size_t cardsDealt() const { return dealt_; }
  std::size_t categoriesCompleted() const { return completed_; }
  std::size_t correctInARow() const { return in_a_row_; }

 private:
  Protocol protocol_;
  Rng rng_;
  std::vector<Card> deck_;
  std::size_t position_ = 0;
  std::size_t passes_dealt_ = 0;
  std::size_t dealt_ = 0;
  std::size_t completed_ = 0;
  std::size_t in_a_row_ = 0;
  Dimension rule_ = Dimension::Color;
  Card current_;
};

}  // namespace hybridcat::eval::wcst
