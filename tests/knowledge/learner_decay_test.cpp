// decay (docs/algorithm.md, D52): a category unseen for longer than its own objects make likely
// fades, with its experiences; with decay = off every category stays, as in the paper.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"
#include "sorting_objects.h"

namespace hybridcat::knowledge {
namespace {

using namespace testing;

// A red apple that perception saw brownish and mottled: no kind of the stream looks like it.
constexpr SortingObject kMisperceived{0.4, 0.05, 0.05, 0.5, 0.7, 0.3};

Learner make(Decay decay) {
  LearnerOptions options = LearnerOptions::defaults();
  options.decay = decay;
  return Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 5)
      .value();
}

// One step, rewarded for the object's true action; returns the reward's summary.
RewardSummary show(Learner& learner, const SortingObject& object, ActionId truth) {
  const Decision d = learner.perceive(object).value();
  return learner.reward(d, d.action == truth ? Reward::Positive : Reward::Negative).value();
}

// Red apples, yellow blocks and brown apples in turn, each rewarded for its action.
void showRegulars(Learner& learner, int rounds) {
  for (int i = 0; i < rounds; ++i) {
    show(learner, kRedApple, kFruitBasket);
    show(learner, kYellowBlock, kToyBox);
    show(learner, kBrownApple, kRubbishBin);
  }
}

std::size_t kinds(const Learner& learner) {
  std::size_t n = 0;
  for (CategoryId id : learner.categoryIds()) {
    n += std::max<std::size_t>(1, learner.findCategory(id)->joints.size());
  }
  return n;
}

// The category that holds the misperceived object after it was shown once.
CategoryId showMisperceived(Learner& learner) {
  const RewardSummary summary = show(learner, kMisperceived, kFruitBasket);
  return summary.object_category;
}

TEST(Decay, AnObjectSeenOnceFadesOnceUnseenForLongerThanItsKindWouldBe) {
  Learner learner = make(Decay::Unseen);
  showRegulars(learner, 4);
  const CategoryId lone = showMisperceived(learner);
  ASSERT_EQ(learner.findCategory(lone)->objects, 1);
  const std::uint64_t seen = learner.step();
  EXPECT_EQ(learner.findCategory(lone)->last_seen, seen);
  const std::size_t world = kinds(learner);
  // Seen once, it is given the silence that one of `world` kinds (the regular ones take 3 steps
  // between their objects, fewer than `world`) is unlikely to keep: log(1 / decay_risk) times
  // as long as such a kind takes to come back.
  const double allowed = -std::log(learner.options().decay_risk) * static_cast<double>(world);
  std::size_t faded_at = 0;
  for (int i = 0; i < 60 && faded_at == 0; ++i) {
    for (const SortingObject* object : {&kRedApple, &kYellowBlock, &kBrownApple}) {
      const ActionId truth = object == &kYellowBlock  ? kToyBox
                             : object == &kBrownApple ? kRubbishBin
                                                      : kFruitBasket;
      const RewardSummary summary = show(learner, *object, truth);
      if (learner.findCategory(lone) != nullptr) continue;
      faded_at = learner.step();
      EXPECT_EQ(summary.faded, 1u);
      const auto events = learner.lastEvents();
      ASSERT_GE(events.size(), 2u);
      EXPECT_EQ(events[events.size() - 2].kind, Event::Kind::Faded);
      EXPECT_EQ(events[events.size() - 2].category, lone);
      EXPECT_EQ(events[events.size() - 2].amount, 1.0);
      EXPECT_EQ(events.back().kind, Event::Kind::Removed);
      EXPECT_EQ(events.back().category, lone);
      break;
    }
  }
  ASSERT_NE(faded_at, 0u) << "never faded";
  EXPECT_EQ(kinds(learner), world - 1) << "the world's kinds changed meanwhile";
  const double silence = static_cast<double>(faded_at - seen);
  EXPECT_GT(silence, allowed);
  EXPECT_LE(silence, allowed + 1.0);
  // The regular kinds are all still known.
  EXPECT_EQ(learner.categoryCount(), 3u);
}

TEST(Decay, OffKeepsEveryCategoryAndNoSteps) {
  Learner learner = make(Decay::Off);
  showRegulars(learner, 4);
  const CategoryId lone = showMisperceived(learner);
  showRegulars(learner, 100);
  ASSERT_NE(learner.findCategory(lone), nullptr);
  for (CategoryId id : learner.categoryIds()) {
    EXPECT_EQ(learner.findCategory(id)->first_seen, 0u);
    EXPECT_EQ(learner.findCategory(id)->last_seen, 0u);
  }
}

TEST(Decay, NoKindIsForgottenInALongStationaryRun) {
  // Six kinds at different rates, the rarest one object in 20, over 5,000 objects: nothing
  // fades, and should anything (a category its kind no longer goes to), every kind keeps a
  // category that admits it; the categories of the paper's scenario form.
  Learner learner = make(Decay::Unseen);
  const std::vector<std::pair<SortingObject, ActionId>> kinds_of_world = {
      {kRedApple, kFruitBasket}, {kGreenApple, kFruitBasket}, {kBrownApple, kRubbishBin},
      {kRedBlock, kToyBox},      {kGreenBlock, kToyBox},      {kYellowBlock, kToyBox}};
  const std::vector<double> shares = {0.3, 0.2, 0.05, 0.2, 0.125, 0.125};
  Rng rng(11);
  std::size_t faded = 0;
  std::vector<char> shown(kinds_of_world.size(), 0);
  for (int step = 0; step < 5000; ++step) {
    double u = rng.uniform01();
    std::size_t k = 0;
    while (k + 1 < shares.size() && u >= shares[k]) u -= shares[k++];
    shown[k] = 1;
    const std::size_t now_faded =
        show(learner, kinds_of_world[k].first, kinds_of_world[k].second).faded;
    faded += now_faded;
    if (now_faded == 0) continue;
    for (std::size_t kind = 0; kind < kinds_of_world.size(); ++kind) {
      if (!shown[kind]) continue;
      bool admitted = false;
      for (CategoryId id : learner.categoryIds()) {
        admitted |= fits(*learner.findCategory(id), learner.schema(), kinds_of_world[kind].first);
      }
      ASSERT_TRUE(admitted) << "kind " << kind << " forgotten at step " << learner.step();
    }
  }
  EXPECT_EQ(faded, 0u);
  EXPECT_EQ(learner.categoryCount(), 3u);
}

TEST(Decay, ARestoredLearnerKeepsTheStepsAndAStateWithoutThemCountsFromNow) {
  Learner learner = make(Decay::Unseen);
  showRegulars(learner, 3);
  showMisperceived(learner);
  const LearnerState state = learner.state();
  EXPECT_EQ(Learner::fromState(state).value().state(), state);
  LearnerState older = state;
  for (Category& c : older.categories) c.first_seen = c.last_seen = 0;
  const Learner restored = Learner::fromState(older).value();
  for (CategoryId id : restored.categoryIds()) {
    EXPECT_EQ(restored.findCategory(id)->first_seen, state.step);
    EXPECT_EQ(restored.findCategory(id)->last_seen, state.step);
  }
  LearnerState damaged = state;
  damaged.categories.front().first_seen = damaged.categories.front().last_seen + 1;
  auto refused = Learner::fromState(damaged);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("first seen"), std::string::npos);
  damaged = state;
  damaged.categories.front().last_seen = state.step + 1;
  EXPECT_FALSE(Learner::fromState(damaged).ok());
}

TEST(Decay, AMergedCategoryKeepsTheEarliestAndLatestSteps) {
  Learner learner = make(Decay::Unseen);
  show(learner, kRedApple, kFruitBasket);
  show(learner, kRedApple, kFruitBasket);
  // A green apple goes to the basket too: its category merges with the red apples'.
  const RewardSummary summary = show(learner, kGreenApple, kFruitBasket);
  ASSERT_GE(summary.merges, 1u);
  const Category& apples = *learner.findCategory(summary.object_category);
  EXPECT_EQ(apples.objects, 3);
  EXPECT_EQ(apples.first_seen, 1u);
  EXPECT_EQ(apples.last_seen, 3u);
}

}  // namespace
}  // namespace hybridcat::knowledge
