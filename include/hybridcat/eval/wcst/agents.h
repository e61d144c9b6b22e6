#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/eval/wcst/cards.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::eval::wcst {

/// Something that sorts cards and is told whether it was right.
class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::size_t choose(const Card& card) = 0;
  virtual Status feedback(const Card& card, std::size_t pile, bool correct) = 0;
  /// The learner's attribute weights (color, form, number, experience); empty for others.
  virtual std::vector<double> weights() const { return {}; }
  /// Categories the agent's knowledge holds; 0 for agents without categories.
  virtual std::size_t categories() const { return 0; }
  /// Whether the last feedback made the agent conclude that the rule changed (the learner's
  /// world change, docs/algorithm.md D25 and D37); false for agents that do not say.
  virtual bool noticedChange() const { return false; }
};

enum class AgentKind {
  Learner,  ///< hybridcat's knowledge unit, cards as three one-hot features
  Random,   ///< a uniformly random pile for every card
  Ideal,    ///< knows the three rules and the shift criterion; sorts by the most probable rule
};
std::string_view toString(AgentKind kind);
/// The names of its values (core/enum_names.h): fromString<AgentKind>(name) parses one.
const EnumNames<AgentKind, 3>& enumNames(AgentKind);

/// Whether the learner sees the key cards. They lie on the table above the piles, so a person
/// sees them all the time; an agent that is never shown them must find out by trial and error
/// what each pile is for.
enum class KeyCards {
  Shown,   ///< before the first card, and again whenever the learner reports a world change
           ///< (it has just forgotten what it knew), each key card is shown and rewarded for
           ///< its own pile; these showings are not trials
  Hidden,  ///< the learner sees only the response cards
};
std::string_view toString(KeyCards key_cards);
/// The names of its values (core/enum_names.h): fromString<KeyCards>(name) parses one.
const EnumNames<KeyCards, 2>& enumNames(KeyCards);

/// `run_length` is the protocol's shift criterion, which the ideal observer knows.
/// `key_cards` matters to the learner only.
Result<std::unique_ptr<Agent>> makeAgent(AgentKind kind,
                                         const knowledge::LearnerOptions& options,
                                         std::size_t run_length,
                                         std::uint64_t seed,
                                         KeyCards key_cards = KeyCards::Shown);

/// The ideal observer: a belief over the three rules, updated by every feedback; after the
/// shift criterion is met, the rule is known to have changed to one of the other two. It sorts
/// by the most probable rule, ties broken uniformly at random.
class IdealObserver : public Agent {
 public:
  IdealObserver(std::size_t run_length, std::uint64_t seed);
  std::size_t choose(const Card& card) override;
  Status feedback(const Card& card, std::size_t pile, bool correct) override;
  const std::array<double, kDimensionCount>& belief() const { return belief_; }

 private:
  std::size_t run_length_;
  Rng rng_;
  std::array<double, kDimensionCount> belief_{1.0 / 3, 1.0 / 3, 1.0 / 3};
  std::size_t in_a_row_ = 0;
};

}  // namespace hybridcat::eval::wcst
