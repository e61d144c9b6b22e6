#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"

namespace hybridcat::vision {
class Perception;
}

namespace hybridcat::eval::sorting {

/// The six object types of the paper's example scenario (section "Example scenario").
enum class SortingType { RedApple, GreenApple, BrownApple, RedBlock, GreenBlock, YellowBlock };
inline constexpr std::size_t kSortingTypeCount = 6;

/// "red-apple", "green-apple", "brown-apple", "red-block", "green-block", "yellow-block".
std::string_view toString(SortingType type);
/// The names of its values (core/enum_names.h): fromString<SortingType>(name) parses one.
const EnumNames<SortingType, kSortingTypeCount>& enumNames(SortingType);

/// Green or red apples into the fruit basket, brown apples into the rubbish bin, blocks into
/// the toy box (actions of ActionSet::sortingScenario()).
ActionId correctAction(SortingType type);

/// How an object's features are produced.
enum class SortingVariant {
  Exact,       ///< One-hot, 100 percent correct: red apple = [1,0,0,0], [1,0].
  Uncertain,   ///< Correctly classified but uncertain, on a 0.05 grid; see uncertainFeatures().
  Images,      ///< Rendered images run through perception with the shipped models.
  Continuous,  ///< Correctly classified, uncertain and continuous; see continuousFeatures().
};
std::string_view toString(SortingVariant variant);
/// The names of its values (core/enum_names.h): fromString<SortingVariant>(name) parses one.
const EnumNames<SortingVariant, 4>& enumNames(SortingVariant);

/// The exact features of a type, in Schema::sortingScenario() order.
std::vector<double> exactFeatures(SortingType type);

/// Uncertain features of a type. Per feature, the true characteristic gets a value drawn
/// uniformly from {0.60, 0.65, ..., 0.95}; the rest, 1 - v, is dealt out in quanta of 0.05,
/// each to a uniformly chosen other characteristic. So the vector sums to 1, its largest value
/// is always the true one (classification stays correct), and values sit on a 0.05 grid like
/// the paper's example [0.8, 0, 0.05, 0.15].
std::vector<double> uncertainFeatures(SortingType type, Rng& rng);

/// Continuous uncertain features of a type, as perception gives them: per feature the true
/// characteristic uniform in [0.55, 1], the remainder split among the other characteristics in
/// uniformly random proportions (FeatureNoise::Continuous). The vector sums to 1 and the true
/// characteristic is the largest, but no two objects share a value.
std::vector<double> continuousFeatures(SortingType type, Rng& rng);

/// What objects a sorting run presents.
struct SortingScenarioOptions {
  /// Objects per run, >= 1.
  std::size_t objects = 100;
  /// Relative frequency of each type (order of SortingType), >= 0, not all 0. The multiset
  /// holds objects * f / sum(f) of each, rounded by largest remainder.
  std::array<double, kSortingTypeCount> frequencies{1, 1, 1, 1, 1, 1};
  SortingVariant variant = SortingVariant::Exact;
  /// The task family (taskFamilies()): "sorting" is the paper's scenario, the only one with
  /// images and `frequencies`; the others use their types' own frequencies.
  std::string family = "sorting";
  /// The Images variant's perception, which sees the rendered objects (e.g. with models of
  /// `hybridcat train --photos` or `--color-inputs abl`); empty: the shipped models.
  std::shared_ptr<const vision::Perception> perception;
  /// The share of objects, in [0, 1], that perception gives the wrong color (miscolored()):
  /// a stream of a few misperceived objects, as the images variant has by itself. Not for the
  /// images variant, nor for a family without a feature "color".
  double miscolor = 0.0;
  /// A supervisor whose preferences differ in degree (docs/algorithm.md, D53): with a value in
  /// (0, 1), each object's second-best action, the one after its correct action in the action
  /// list (the first after the last), is rewarded this instead of -1; the correct action stays
  /// the best (+1), and wrong actions are still those other than it. 0: none; in [0, 1).
  double second_best = 0.0;

  std::optional<Error> validate() const;
};

/// How many objects of each type the multiset holds.
std::array<std::size_t, kSortingTypeCount> typeCounts(const SortingScenarioOptions& options);

/// The types of a scenario's multiset in order: typeCounts() of each, red apples first.
std::vector<SortingType> multisetTypes(const SortingScenarioOptions& options);

/// The fixed multiset of a scenario, types in order (red apples first). Uncertain features and
/// the Images variant's scenes (see makeImageMultiset()) are drawn from `rng` once, so every
/// permutation presents the same feature vectors.
Result<ObjectStream> makeSortingMultiset(const SortingScenarioOptions& options, Rng& rng);

/// The stream with each object, with probability `share`, seen in a wrong color: the values of
/// its feature "color" at its true characteristic (the largest) and at another one drawn
/// uniformly are swapped, so its noise stays as drawn while its color is wrong. The supervisor
/// still rewards the object's true action. Its type becomes "TYPE-seen-COLOR"
/// (isMiscolored()). A stream without a feature "color" is returned unchanged.
ObjectStream miscolored(const ObjectStream& stream, double share, Rng& rng);

/// The stream with each object's second-best action (the one after its correct action, the
/// first after the last) rewarded `reward` instead of -1 (SortingScenarioOptions::second_best).
/// A stream of one action is returned unchanged.
ObjectStream withSecondBest(const ObjectStream& stream, double reward);

/// Whether a stream's type names an object miscolored() gave a wrong color.
bool isMiscolored(std::string_view type);

/// The same items in a uniformly random order (Fisher-Yates with Rng). Items with a
/// first_position are then moved, in their drawn order, each to a uniformly drawn place no
/// earlier than it (or the end, for a stream too short).
ObjectStream shuffled(const ObjectStream& stream, Rng& rng);

}  // namespace hybridcat::eval::sorting
