#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/knowledge/category.h"

namespace hybridcat::knowledge {

/// Which rule of the paper's action selection chose an action (paper: Action selection).
enum class SelectionRule : std::uint8_t {
  OwnExperience,  ///< Rule 1: the category itself has a positive experience with the action.
  Analogy,        ///< Rule 2: a positively similar category has; the action is not negative
                  ///< with the category or the most similar one.
  Untried,        ///< Rule 3: random among actions without a negative experience.
  AllNegative,    ///< Rule 3 with nothing left: every action failed, so random among all.
  RetryFailed,    ///< Rule 3 from a supervisor seen to lapse: a failed action while others are
                  ///< untried, its failures likelier lapses than they are right (D63).
  Exploration,    ///< With probability rho_ra the rules were skipped for a random action.
};

std::string_view toString(SelectionRule rule);
/// The names of its values (core/enum_names.h): fromString<SelectionRule>("analogy").
const EnumNames<SelectionRule, 6>& enumNames(SelectionRule);

/// What the learner decided for a perceived object, and why.
struct Decision {
  std::uint64_t step = 0;             ///< 1 for the first object perceived, and so on.
  CategoryId category = kNoCategory;  ///< The category the object was counted in.
  bool new_category = false;          ///< True when the object fitted nothing and founded it.
  /// The chosen action. A caller that performed another action (a demonstration, say) may
  /// set this to that action before calling Learner::reward.
  ActionId action = 0;
  SelectionRule rule = SelectionRule::Untried;
  /// For SelectionRule::Analogy, the category whose positive experience was borrowed.
  CategoryId analogy = kNoCategory;
  /// Its normalised similarity to `category`.
  double analogy_similarity = 0.0;
  /// The most similar other category and its normalised similarity, whatever the rule
  /// (kNoCategory when the graph holds one category).
  CategoryId most_similar = kNoCategory;
  double most_similar_similarity = 0.0;

  bool operator==(const Decision&) const = default;
};

/// Why weights moved (paper: Dynamic Weight Adaption, its three cases; Witness for
/// LearnerOptions::weight_evidence = every-witness).
enum class WeightCause : std::uint8_t { Merge, Split, Contradiction, Witness };
std::string_view toString(WeightCause cause);
const EnumNames<WeightCause, 4>& enumNames(WeightCause);

/// A structural change of the knowledge graph, reported so that harnesses and user interfaces
/// can follow category membership without guessing.
struct Event {
  enum class Kind : std::uint8_t {
    Created,         ///< `category` was founded by the perceived object.
    Assigned,        ///< The perceived object fitted `category` and was counted in it.
    Split,           ///< The perceived object left `other` and founded `category`.
    Merged,          ///< `other` was merged into `category` and no longer exists.
    Removed,         ///< `category` lost its last object (by a split) or faded, and no longer
                     ///< exists.
    WeightsAdapted,  ///< `attribute` lost `amount` (the others gained it), for `cause`;
                     ///< `category` and `other` are the pair that caused it.
    WorldChanged,    ///< A reward showed the world changed (LearnerOptions::world_change =
                     ///< forget-all): every category but `category` forgot its experiences;
                     ///< `other` is the category whose contradicted experience showed it
                     ///< (`category` itself when the object was contradicted).
    Relearned,       ///< `category` replaced its experiences by the new reward: contradicted
                     ///< again before any confirmation (Contradiction::OverwriteRepeated), or
                     ///< holding only the very object and contradicted without the world
                     ///< having changed (D23, D55).
    Doubted,         ///< A reward against `category`'s confirmed experience with the action
                     ///< was held as a possible lapse (LearnerOptions::lapses = doubt): it
                     ///< changed nothing, and the next reward of that action decides.
    Faded,           ///< `category`, unseen for longer than its objects so far make likely
                     ///< (LearnerOptions::decay = unseen), is forgotten with its `amount`
                     ///< objects and its experiences; a Removed event follows.
  };
  Kind kind = Kind::Created;
  std::uint64_t step = 0;
  CategoryId category = kNoCategory;
  CategoryId other = kNoCategory;
  WeightCause cause = WeightCause::Merge;
  std::size_t attribute = 0;
  double amount = 0.0;

  bool operator==(const Event&) const = default;
};

std::string_view toString(Event::Kind kind);
const EnumNames<Event::Kind, 10>& enumNames(Event::Kind);

/// What a reward did to the knowledge.
struct RewardSummary {
  bool experience_changed = false;  ///< The category's experience with the action changed.
  bool split = false;               ///< The object was split off into a new category.
  std::size_t merges = 0;           ///< Category merges that followed.
  std::size_t weight_adaptions = 0;
  /// The reward was held as a possible lapse (Event::Kind::Doubted) and changed nothing.
  bool doubted = false;
  /// Categories forgotten after the reward, unseen too long (Event::Kind::Faded).
  std::size_t faded = 0;
  /// Where the rewarded object is now (after any split and merges).
  CategoryId object_category = kNoCategory;

  bool operator==(const RewardSummary&) const = default;
};

}  // namespace hybridcat::knowledge
