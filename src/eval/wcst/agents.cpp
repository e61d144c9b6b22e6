#include "hybridcat/eval/wcst/agents.h"

#include <algorithm>

#include "hybridcat/knowledge/learner.h"

namespace hybridcat::eval::wcst {
namespace {

class RandomAgent : public Agent {
 public:
  explicit RandomAgent(std::uint64_t seed) : rng_(seed) {}
  std::size_t choose(const Card&) override { return rng_.uniformIndex(kPileCount); }
  Status feedback(const Card&, std::size_t, bool) override { return Ok{}; }

 private:
  Rng rng_;
};

class LearnerAgent : public Agent {
 public:
  LearnerAgent(knowledge::Learner learner, KeyCards key_cards)
      : learner_(std::move(learner)), key_cards_(key_cards) {}

  Status start() { return key_cards_ == KeyCards::Shown ? showKeyCards() : Status(Ok{}); }

  std::size_t choose(const Card& card) override {
    auto decision = learner_.perceive(cardFeatures(card));
    decision_ = *decision;  // cards are always valid objects
    return decision_.action;
  }
  Status feedback(const Card&, std::size_t pile, bool correct) override {
    decision_.action = pile;
    auto summary = learner_.reward(
        decision_, correct ? knowledge::Reward::Positive : knowledge::Reward::Negative);
    if (!summary) return summary.error();
    noticed_change_ = worldChanged();
    if (key_cards_ == KeyCards::Shown && noticed_change_) return showKeyCards();
    return Ok{};
  }
  std::vector<double> weights() const override {
    return {learner_.weights().begin(), learner_.weights().end()};
  }
  std::size_t categories() const override { return learner_.categoryCount(); }
  bool noticedChange() const override { return noticed_change_; }

 private:
  bool worldChanged() const {
    const auto events = learner_.lastEvents();
    return std::any_of(events.begin(), events.end(), [](const knowledge::Event& e) {
      return e.kind == knowledge::Event::Kind::WorldChanged;
    });
  }
  Status showKeyCards() {
    for (std::size_t pile = 0; pile < kPileCount; ++pile) {
      auto decision = learner_.perceive(cardFeatures(keyCard(pile)));
      if (!decision) return decision.error();
      decision->action = pile;
      auto summary = learner_.reward(*decision, knowledge::Reward::Positive);
      if (!summary) return summary.error();
    }
    return Ok{};
  }

  knowledge::Learner learner_;
  KeyCards key_cards_;
  bool noticed_change_ = false;
  knowledge::Decision decision_;
};

}  // namespace

namespace {
constexpr EnumNames<AgentKind, 3> kAgentKindNames{"agent",
                                                  {{{AgentKind::Learner, "learner"},
                                                    {AgentKind::Random, "random"},
                                                    {AgentKind::Ideal, "ideal"}}}};
}  // namespace

const EnumNames<AgentKind, 3>& enumNames(AgentKind) { return kAgentKindNames; }
std::string_view toString(AgentKind kind) { return kAgentKindNames.name(kind); }

namespace {
constexpr EnumNames<KeyCards, 2> kKeyCardsNames{
    "key-card setting", {{{KeyCards::Shown, "shown"}, {KeyCards::Hidden, "hidden"}}}};
}  // namespace

const EnumNames<KeyCards, 2>& enumNames(KeyCards) { return kKeyCardsNames; }
std::string_view toString(KeyCards key_cards) { return kKeyCardsNames.name(key_cards); }

Result<std::unique_ptr<Agent>> makeAgent(AgentKind kind,
                                         const knowledge::LearnerOptions& options,
                                         std::size_t run_length,
                                         std::uint64_t seed,
                                         KeyCards key_cards) {
  switch (kind) {
    case AgentKind::Random:
      return std::unique_ptr<Agent>(std::make_unique<RandomAgent>(seed));
    case AgentKind::Ideal:
      return std::unique_ptr<Agent>(std::make_unique<IdealObserver>(run_length, seed));
    case AgentKind::Learner:
      break;
  }
  auto learner = knowledge::Learner::create(cardSchema(), pileActions(), options, seed);
  if (!learner) return learner.error();
  auto agent = std::make_unique<LearnerAgent>(std::move(*learner), key_cards);
  if (auto status = agent->start(); !status) return status.error();
  return std::unique_ptr<Agent>(std::move(agent));
}

IdealObserver::IdealObserver(std::size_t run_length, std::uint64_t seed)
    : run_length_(run_length), rng_(seed) {}

std::size_t IdealObserver::choose(const Card& card) {
  const double best = *std::max_element(belief_.begin(), belief_.end());
  std::size_t ties = 0;
  for (double b : belief_) ties += b == best;
  std::size_t pick = rng_.uniformIndex(ties);
  for (std::size_t r = 0; r < kDimensionCount; ++r) {
    if (belief_[r] == best && pick-- == 0) return correctPile(card, static_cast<Dimension>(r));
  }
  return 0;
}

Status IdealObserver::feedback(const Card& card, std::size_t pile, bool correct) {
  double total = 0.0;
  for (std::size_t r = 0; r < kDimensionCount; ++r) {
    const bool would_be_correct = correctPile(card, static_cast<Dimension>(r)) == pile;
    if (would_be_correct != correct) belief_[r] = 0.0;
    total += belief_[r];
  }
  if (total == 0.0) {
    belief_.fill(1.0 / 3);  // cannot happen under the protocol; recover rather than divide by 0
  } else {
    for (double& b : belief_) b /= total;
  }
  in_a_row_ = correct ? in_a_row_ + 1 : 0;
  if (in_a_row_ == run_length_) {
    // The rule changes to one of the two others.
    std::array<double, kDimensionCount> next{};
    for (std::size_t r = 0; r < kDimensionCount; ++r) {
      for (std::size_t s = 0; s < kDimensionCount; ++s) {
        if (s != r) next[s] += belief_[r] / 2.0;
      }
    }
    belief_ = next;
    in_a_row_ = 0;
  }
  return Ok{};
}

}  // namespace hybridcat::eval::wcst
