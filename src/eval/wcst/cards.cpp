#include "hybridcat/eval/wcst/cards.h"

namespace hybridcat::eval::wcst {
namespace {

constexpr std::array<std::string_view, 4> kColors{"red", "green", "yellow", "blue"};
constexpr std::array<std::string_view, 4> kForms{"triangle", "star", "cross", "circle"};
constexpr std::array<std::string_view, 4> kFormsPlural{"triangles", "stars", "crosses", "circles"};
constexpr std::array<std::string_view, 4> kNumbers{"one", "two", "three", "four"};
constexpr EnumNames<Dimension, kDimensionCount> kDimensionNames{
    "dimension",
    {{{Dimension::Color, "color"}, {Dimension::Form, "form"}, {Dimension::Number, "number"}}}};

}  // namespace

const EnumNames<Dimension, kDimensionCount>& enumNames(Dimension) { return kDimensionNames; }
std::string_view toString(Dimension dimension) { return kDimensionNames.name(dimension); }

std::string describe(const Card& card) {
  const std::size_t n = card[Dimension::Number];
  return std::to_string(n + 1) + " " + std::string(kColors[card[Dimension::Color]]) + " " +
         std::string(n == 0 ? kForms[card[Dimension::Form]] : kFormsPlural[card[Dimension::Form]]);
}

Card keyCard(std::size_t pile) {
  const auto v = static_cast<std::uint8_t>(pile);
  return Card{{v, v, v}};
}

std::vector<Dimension> matchingDimensions(const Card& card, std::size_t pile) {
  std::vector<Dimension> out;
  for (Dimension d : {Dimension::Color, Dimension::Form, Dimension::Number}) {
    if (card[d] == pile) out.push_back(d);
  }
  return out;
}

Schema cardSchema() {
  return Schema::create({{"color", {kColors.begin(), kColors.end()}},
                         {"form", {kForms.begin(), kForms.end()}},
                         {"number", {kNumbers.begin(), kNumbers.end()}}})
      .value();
}

ActionSet pileActions() {
  return ActionSet::create({"pile-1", "pile-2", "pile-3", "pile-4"}).value();
}

std::vector<double> cardFeatures(const Card& card) {
  std::vector<double> values(12, 0.0);
  for (std::size_t d = 0; d < kDimensionCount; ++d) values[4 * d + card.value[d]] = 1.0;
  return values;
}

std::vector<Card> allCards(bool without_key_cards) {
  std::vector<Card> cards;
  for (std::uint8_t c = 0; c < 4; ++c) {
    for (std::uint8_t f = 0; f < 4; ++f) {
      for (std::uint8_t n = 0; n < 4; ++n) {
        if (without_key_cards && c == f && f == n) continue;
        cards.push_back(Card{{c, f, n}});
      }
    }
  }
  return cards;
}

}  // namespace hybridcat::eval::wcst
