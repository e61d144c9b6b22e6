#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/core/schema.h"

namespace hybridcat::eval::wcst {

/// The three sorting principles of the Wisconsin Card Sorting Test (paper: section "Wisconsin
/// Card Sorting Test"), which are also the three features of a card.
enum class Dimension : std::uint8_t { Color, Form, Number };
inline constexpr std::size_t kDimensionCount = 3;
std::string_view toString(Dimension dimension);
/// The names of its values (core/enum_names.h): fromString<Dimension>("form").
const EnumNames<Dimension, kDimensionCount>& enumNames(Dimension);

/// A response card: a color, a form and a number of symbols, each an index 0..3 into
/// red/green/yellow/blue, triangle/star/cross/circle and one..four.
struct Card {
  std::array<std::uint8_t, kDimensionCount> value{};

  std::uint8_t operator[](Dimension d) const { return value[static_cast<std::size_t>(d)]; }
  bool operator==(const Card&) const = default;
};

/// "2 green stars".
std::string describe(const Card& card);

/// The four key cards: one red triangle, two green stars, three yellow crosses, four blue
/// circles. Key card i has value i in every dimension, so the pile that matches a card under a
/// principle is the card's value in that dimension.
inline constexpr std::size_t kPileCount = 4;
Card keyCard(std::size_t pile);

/// The pile that is correct for `card` under `rule`.
inline std::size_t correctPile(const Card& card, Dimension rule) { return card[rule]; }

/// The dimensions under which sorting `card` on `pile` would be correct (empty: none).
std::vector<Dimension> matchingDimensions(const Card& card, std::size_t pile);

/// color(red,green,yellow,blue) form(triangle,star,cross,circle) number(one,two,three,four).
Schema cardSchema();
/// pile-1 .. pile-4, named after the key cards' number of symbols.
ActionSet pileActions();
/// One-hot features of a card in cardSchema() order.
std::vector<double> cardFeatures(const Card& card);

/// All 64 combinations, or the 60 not identical to a key card.
std::vector<Card> allCards(bool without_key_cards);

}  // namespace hybridcat::eval::wcst
