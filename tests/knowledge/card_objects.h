#pragma once

#include <cstddef>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/schema.h"

// The card-sorting test's world (docs/wcst.md): cards of a color, a form and a number, one-hot
// in each, and four piles, pile i holding the key card of color, form and number i.
namespace hybridcat::knowledge::testing {

inline Schema cardSchema() {
  return Schema::create({{"color", {"red", "green", "yellow", "blue"}},
                         {"form", {"triangle", "star", "cross", "circle"}},
                         {"number", {"one", "two", "three", "four"}}})
      .value();
}

inline ActionSet cardPiles() {
  return ActionSet::create({"pile-1", "pile-2", "pile-3", "pile-4"}).value();
}

inline std::vector<double> card(std::size_t color, std::size_t form, std::size_t number) {
  std::vector<double> values(12, 0.0);
  values[color] = values[4 + form] = values[8 + number] = 1.0;
  return values;
}

}  // namespace hybridcat::knowledge::testing
