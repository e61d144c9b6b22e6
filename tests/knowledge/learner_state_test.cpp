// A learner restored from its state continues exactly as the original would have.

#include "learner_state.h"

#include <gtest/gtest.h>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"

namespace hybridcat::knowledge {
namespace {

using testing::snapshot;

std::vector<double> randomObject(Rng& rng) {
  std::vector<double> v(6);
  for (std::size_t f = 0; f < 2; ++f) {
    const std::size_t begin = f == 0 ? 0 : 4, end = f == 0 ? 4 : 6;
    double sum = 0;
    for (std::size_t i = begin; i < end; ++i) sum += v[i] = std::round(rng.uniform01() * 4) + 0.1;
    for (std::size_t i = begin; i < end; ++i) v[i] /= sum;
  }
  return v;
}

void feed(Learner& learner, Rng& rng, int steps, std::vector<Decision>* decisions = nullptr) {
  for (int i = 0; i < steps; ++i) {
    const auto object = randomObject(rng);
    const Decision d = learner.perceive(object).value();
    if (decisions) decisions->push_back(d);
    const Reward r = object[0] > 0.3 ? (d.action == 1 ? Reward::Positive : Reward::Negative)
                                     : (d.action == 0 ? Reward::Positive : Reward::Negative);
    ASSERT_TRUE(learner.reward(d, r).ok());
  }
}

TEST(LearnerState, RestoredLearnerContinuesIdentically) {
  for (const char* preset : {"default", "reference", "relearning"}) {
    LearnerOptions options = LearnerOptions::preset(preset).value();
    options.rho_ra = 0.1;  // the random engine's state matters too
    Learner learner =
        Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 8)
            .value();
    Rng inputs(3);
    feed(learner, inputs, 300);
    Learner restored = Learner::fromState(learner.state()).value();
    EXPECT_EQ(snapshot(restored), snapshot(learner));
    EXPECT_EQ(restored.state(), learner.state());

    Rng a = inputs, b = inputs;
    std::vector<Decision> next_original, next_restored;
    feed(learner, a, 200, &next_original);
    feed(restored, b, 200, &next_restored);
    EXPECT_EQ(next_original, next_restored) << preset;
    EXPECT_EQ(snapshot(restored), snapshot(learner)) << preset;
  }
}

// Merges and restarts free slots that later categories reuse, so the original's slots are laid
// out otherwise than a restored learner's, which takes them oldest first. Sums over the
// categories (the votes of rule 2, the evidence of a change, the witnesses' weight moves) must
// not depend on the layout: after every step both hold the same state, to the last bit.
TEST(LearnerState, ARestoredLearnerRoundsItsSumsAsTheOriginal) {
  for (const char* preset : {"default", "relearning"}) {
    LearnerOptions options = LearnerOptions::preset(preset).value();
    options.rho_ra = 0.1;
    Learner learner =
        Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 8)
            .value();
    Rng inputs(3);
    feed(learner, inputs, 300);
    ASSERT_GE(learner.worldChanges(), 2u) << preset;  // the default's world is volatile by now
    Learner restored = Learner::fromState(learner.state()).value();
    for (int step = 0; step < 200; ++step) {
      Rng a = inputs, b = inputs;
      feed(learner, a, 1);
      feed(restored, b, 1);
      inputs = a;
      ASSERT_EQ(restored.state(), learner.state()) << preset << ", step " << step;
    }
  }
}

// A graph of more categories than the learner keeps rows of similarities for: rows are given up
// and computed again, and a restored learner, which starts with none, must still agree with the
// original on every similarity and decision.
TEST(LearnerState, GraphsBeyondTheCachedRowsContinueIdentically) {
  LearnerOptions options = LearnerOptions::defaults();
  options.theta_mc = 1.0;                                  // no merges: the graph grows
  options.weight_evidence = WeightEvidence::EveryWitness;  // the weights move as well
  Learner learner =
      Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(), options, 5).value();
  Rng inputs(9);
  auto continuous = [&inputs] {
    std::vector<double> v(6);
    for (double& x : v) x = inputs.uniform01();
    return v;
  };
  std::vector<std::vector<double>> seen;
  while (learner.categoryCount() < 600 && seen.size() < 3000) {
    seen.push_back(continuous());
    const Decision d = learner.perceive(seen.back()).value();
    const bool right = (seen.back()[0] > 0.5) == (d.action == 1);
    ASSERT_TRUE(learner.reward(d, right ? Reward::Positive : Reward::Negative).ok());
  }
  ASSERT_GT(learner.categoryCount(), 300u);
  Learner restored = Learner::fromState(learner.state()).value();
  const auto ids = learner.categoryIds();
  for (std::size_t i = 0; i < ids.size(); i += 7) {
    for (std::size_t j = 0; j < ids.size(); j += 11) {
      ASSERT_EQ(restored.similarity(ids[i], ids[j]), learner.similarity(ids[i], ids[j]));
    }
  }
  // Objects seen before fit categories whose rows were given up long ago.
  for (std::size_t k = 0; k < 400; ++k) {
    const auto& object = seen[(k * 37) % seen.size()];
    const Decision a = learner.perceive(object).value();
    const Decision b = restored.perceive(object).value();
    ASSERT_EQ(a, b) << k;
    const Reward r = (a.action == 2) ? Reward::Positive : Reward::Negative;
    ASSERT_TRUE(learner.reward(a, r).ok());
    ASSERT_TRUE(restored.reward(b, r).ok());
  }
  EXPECT_EQ(snapshot(restored), snapshot(learner));
  EXPECT_EQ(restored.state(), learner.state());
}

TEST(LearnerState, DamagedStatesAreRefused) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 1)
                        .value();
  Rng inputs(4);
  feed(learner, inputs, 50);
  const LearnerState good = learner.state();
  ASSERT_GE(good.categories.size(), 1u);

  LearnerState s = good;
  s.weights[0] += 0.5;
  EXPECT_FALSE(Learner::fromState(s).ok());
  s = good;
  s.categories[0].objects += 1;
  auto refused = Learner::fromState(s);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("counts"), std::string::npos);
  s = good;
  s.categories[0].features[0][0].bounds[0].upper = 1.5;
  EXPECT_FALSE(Learner::fromState(s).ok());
  s = good;
  s.categories[0].experiences.pop_back();
  EXPECT_FALSE(Learner::fromState(s).ok());
  s = good;
  s.rng = "not an engine";
  EXPECT_FALSE(Learner::fromState(s).ok());
  s = good;
  s.next_id = 1;
  EXPECT_FALSE(Learner::fromState(s).ok());
  s = good;
  s.options.theta_mc = 4;
  EXPECT_FALSE(Learner::fromState(s).ok());
}

}  // namespace
}  // namespace hybridcat::knowledge
