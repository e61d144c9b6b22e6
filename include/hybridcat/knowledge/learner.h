#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/knowledge/category.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/learner_options.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::knowledge {

/// The symbolic knowledge unit of the paper (section "Knowledge Management"): a graph of
/// object categories that learns online from perceived objects and a supervisor's rewards.
///
/// One learning step is perceive() followed by reward():
///
///   auto learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
///                                  LearnerOptions::defaults(), /*seed=*/1).value();
///   auto decision = learner.perceive(red_apple).value();   // category, action and why
///   learner.reward(decision, Reward::Positive).value();     // split, merge, adapt weights
///
/// perceive() counts the object in the category it fits (or founds a new one), keeps the
/// similarities current and selects an action. reward() records the experience, splits the
/// object off on a contradicting reward (under the default `contradiction` option a category
/// holding only that very object has its experience replaced instead), adapts the weights and
/// merges categories while any pair reaches theta_mc; with decay = unseen it then forgets the
/// categories unseen for longer than their own objects make likely. Only the latest decision
/// can be rewarded; perceiving again forgoes the reward of the previous one (the object stays
/// counted).
///
/// Bad input (wrong length, NaN, values outside [0, 1], an unknown action, a stale decision)
/// returns an Error and leaves the learner unchanged. The same seed and inputs give the same
/// run. Similarities are cached per attribute and combined with the current weights, so a
/// step recomputes only the similarities of the categories it changed, and a step that changes
/// no structure allocates no memory. Beyond a few thousand categories only the most recently
/// read categories' similarities are kept (docs/algorithm.md, D39), so memory grows linearly.
///
/// A Learner is a value: copying it copies the whole knowledge (useful for undo). It is used by
/// one thread at a time: even its const functions may fill the similarity cache.
class Learner {
 public:
  /// Validates the options; `seed` drives every random choice.
  static Result<Learner> create(Schema schema,
                                ActionSet actions,
                                LearnerOptions options,
                                std::uint64_t seed);

  /// Restores a learner from a state (a store, an export file). The state is checked
  /// completely (options, weights, every category against the schema and actions, ids, counts),
  /// and a damaged one is refused with an error naming what is wrong.
  static Result<Learner> fromState(LearnerState state);

  /// The learner's knowledge between steps. A decision awaiting its reward is not part of it.
  LearnerState state() const;
  /// state() without its categories: the counters, weights, random engine and scores. With
  /// categoryIds() and findCategory() a store can write only the categories that changed.
  LearnerState stateWithoutCategories() const;

  Learner(const Learner& other);
  Learner& operator=(const Learner& other);
  Learner(Learner&&) noexcept;
  Learner& operator=(Learner&&) noexcept;
  ~Learner();

  /// Perceives one object (schema().valueCount() values in [0, 1]) and decides what to do.
  Result<Decision> perceive(std::span<const double> object);

  /// Learns from the reward for the latest decision. `decision.action` may have been changed
  /// to the action actually performed.
  Result<RewardSummary> reward(const Decision& decision, Reward reward);
  /// The same for a graded reward in [-1, 1] (D53): its sign acts as Reward does (+1 is
  /// Reward::Positive exactly), and with reward_values = estimate the experience it confirms
  /// or sets keeps the mean of such rewards, so that a good action can be told from a better.
  Result<RewardSummary> reward(const Decision& decision, double value);

  /// The structural events of the latest perceive() or reward() call, in order. Valid until
  /// the next call.
  std::span<const Event> lastEvents() const;

  /// Called for every event as it happens (in addition to lastEvents()); empty to stop.
  void setEventListener(std::function<void(const Event&)> listener);

  const Schema& schema() const;
  const ActionSet& actions() const;
  const LearnerOptions& options() const;
  /// The options as the learner applies them now: options(), except that once its world has
  /// changed volatile_after times (volatility = relearn) theta_mc, delta_aw, theta_wc and
  /// weight_evidence take relearning()'s values.
  LearnerOptions activeOptions() const;
  /// World changes noticed so far.
  std::uint64_t worldChanges() const;

  /// Objects perceived so far.
  std::uint64_t step() const;
  /// The decision awaiting its reward, if any.
  const Decision* pendingDecision() const;

  std::size_t categoryCount() const;
  /// Ids of the current categories, oldest first.
  std::vector<CategoryId> categoryIds() const;
  /// The category with this id, or nullptr when it does not exist (any more).
  const Category* findCategory(CategoryId id) const;

  /// The current weights: one per feature, then the experience weight.
  std::span<const double> weights() const;

  /// Normalised similarity of two categories: equation 1 divided by the sum of the weights,
  /// in [-1, 1]. Throws std::out_of_range for an unknown id.
  double similarity(CategoryId a, CategoryId b) const;
  /// The per-attribute similarities (equation 2 per feature, then sigma_e), unweighted.
  std::vector<double> attributeSimilarities(CategoryId a, CategoryId b) const;

  /// The full matrix of normalised similarities over categoryIds(), row-major; the diagonal
  /// is 1.
  std::vector<double> similarityMatrix() const;

 private:
  struct Impl;
  explicit Learner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hybridcat::knowledge
