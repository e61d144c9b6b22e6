#pragma once

#include <array>

#include "hybridcat/core/action_set.h"

// Exact (one-hot) objects of the paper's example scenario, in the order of
// Schema::sortingScenario(): color red, green, yellow, brown; shape circular, rectangular.
namespace hybridcat::knowledge::testing {

using SortingObject = std::array<double, 6>;

inline constexpr SortingObject kRedApple{1, 0, 0, 0, 1, 0};
inline constexpr SortingObject kGreenApple{0, 1, 0, 0, 1, 0};
inline constexpr SortingObject kBrownApple{0, 0, 0, 1, 1, 0};
inline constexpr SortingObject kRedBlock{1, 0, 0, 0, 0, 1};
inline constexpr SortingObject kGreenBlock{0, 1, 0, 0, 0, 1};
inline constexpr SortingObject kYellowBlock{0, 0, 1, 0, 0, 1};

inline constexpr ActionId kToyBox = 0;
inline constexpr ActionId kFruitBasket = 1;
inline constexpr ActionId kRubbishBin = 2;

}  // namespace hybridcat::knowledge::testing
