// Invariants over many random object and reward streams, every step checked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <vector>

#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/similarity.h"
#include "learner_state.h"

namespace hybridcat::knowledge {
namespace {

using testing::snapshot;

// Draws sorting-scenario objects: one of six types, exact or with uncertainty.
std::vector<double> drawObject(Rng& rng, int type, bool uncertain) {
  static const int kColor[6] = {0, 1, 3, 0, 1, 2};  // red, green, brown apple; r, g, y block
  std::vector<double> values(6, 0.0);
  values[static_cast<std::size_t>(kColor[type])] = 1.0;
  values[type < 3 ? 4u : 5u] = 1.0;
  if (uncertain) {
    for (std::size_t f = 0; f < 2; ++f) {
      const std::size_t begin = f == 0 ? 0 : 4, end = f == 0 ? 4 : 6;
      double sum = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        values[i] = values[i] * 0.7 + 0.3 * rng.uniform01();
        sum += values[i];
      }
      for (std::size_t i = begin; i < end; ++i) values[i] /= sum;
    }
  }
  return values;
}

struct StreamSetup {
  LearnerOptions options;
  bool uncertain;
  bool consistent_rewards;  // rewards from the scenario's rule, or entirely random
  std::uint64_t seed;
};

LearnerOptions randomOptions(Rng& rng) {
  LearnerOptions options =
      rng.bernoulli(0.5) ? LearnerOptions::reference() : LearnerOptions::defaults();
  options.theta_mc = -0.2 + 1.2 * rng.uniform01();
  options.delta_aw = 0.3 * rng.uniform01();
  options.theta_mf = 0.6 * rng.uniform01();
  options.rho_ra = rng.bernoulli(0.3) ? 0.2 : 0.0;
  options.fit_tie = static_cast<FitTieRule>(rng.uniformIndex(3));
  options.weight_evidence = static_cast<WeightEvidence>(rng.uniformIndex(3));
  options.change_detection = static_cast<ChangeDetection>(rng.uniformIndex(2));
  options.change_hazard = rng.bernoulli(0.5) ? 0.01 : 0.49 * rng.uniform01() + 1e-3;
  options.change_attention = static_cast<ChangeAttention>(rng.uniformIndex(2));
  options.world_change_categories = static_cast<WorldChangeCategories>(rng.uniformIndex(2));
  options.theta_wc = rng.bernoulli(0.5) ? 1.0 : rng.uniform01();
  options.world_change_weights =
      rng.bernoulli(0.5) ? WorldChangeWeights::Equalize : WorldChangeWeights::Keep;
  options.merge_conflict = static_cast<MergeConflict>(rng.uniformIndex(3));
  options.merge_evidence = static_cast<MergeEvidence>(rng.uniformIndex(4));
  options.theta_mn = rng.bernoulli(0.5) ? 1.0 : rng.uniform01();
  options.feature_merge = static_cast<FeatureMerge>(rng.uniformIndex(2));
  options.repeated_surprise = static_cast<RepeatedSurprise>(rng.uniformIndex(2));
  options.doubted_surprise = static_cast<DoubtedSurprise>(rng.uniformIndex(2));
  options.doubt_settled_by = static_cast<DoubtSettledBy>(rng.uniformIndex(2));
  options.failed_retry = static_cast<FailedRetry>(rng.uniformIndex(3));
  options.contradiction = static_cast<Contradiction>(rng.uniformIndex(3));
  options.feature_similarity = static_cast<FeatureSimilarity>(rng.uniformIndex(4));
  options.analogy_rule = static_cast<AnalogyRule>(rng.uniformIndex(2));
  options.merge_check = static_cast<MergeCheck>(rng.uniformIndex(3));
  options.untried_choice = static_cast<UntriedChoice>(rng.uniformIndex(3));
  options.untried_ties = static_cast<UntriedTies>(rng.uniformIndex(2));
  options.change_alternative = static_cast<ChangeAlternative>(rng.uniformIndex(2));
  options.merge_span = static_cast<MergeSpan>(rng.uniformIndex(2));
  options.volatility = static_cast<Volatility>(rng.uniformIndex(2));
  options.volatile_after = static_cast<double>(1 + rng.uniformIndex(3));
  options.decay = static_cast<Decay>(rng.uniformIndex(2));
  return options;
}

void checkInvariants(const Learner& learner, std::uint64_t objects_counted) {
  const auto weights = learner.weights();
  double weight_sum = 0.0;
  for (double w : weights) {
    ASSERT_GE(w, 0.0);
    weight_sum += w;
  }
  ASSERT_NEAR(weight_sum, static_cast<double>(weights.size()), 1e-9);

  const auto ids = learner.categoryIds();
  std::int64_t total = 0;
  for (CategoryId id : ids) {
    const Category& c = *learner.findCategory(id);
    ASSERT_GT(c.objects, 0);
    total += c.objects;
    for (std::size_t f = 0; f < c.features.size(); ++f) {
      std::int64_t counted = 0;
      double probability = 0.0;
      for (std::size_t v = 0; v < c.features[f].size(); ++v) {
        const IntervalVector& vector = c.features[f][v];
        ASSERT_GT(vector.count, 0);
        counted += vector.count;
        probability += c.probability(f, v);
        for (const Interval& interval : vector.bounds) ASSERT_LE(interval.lower, interval.upper);
      }
      ASSERT_EQ(counted, c.objects);
      ASSERT_NEAR(probability, 1.0, 1e-12);
    }
  }
  ASSERT_EQ(total, static_cast<std::int64_t>(objects_counted));
  // What Learner::fromState() requires of a state: a step founds at most two categories.
  ASSERT_LE(learner.stateWithoutCategories().next_id, 2 * learner.step() + 1);

  for (CategoryId a : ids) {
    for (CategoryId b : ids) {
      if (a == b) continue;
      const double s = learner.similarity(a, b);
      ASSERT_DOUBLE_EQ(s, learner.similarity(b, a));
      ASSERT_GE(s, -1.0 - 1e-12);
      ASSERT_LE(s, 1.0 + 1e-12);
      // The cached per-attribute similarities equal a fresh computation.
      const Category& ca = *learner.findCategory(a);
      const Category& cb = *learner.findCategory(b);
      const auto cached = learner.attributeSimilarities(a, b);
      for (std::size_t f = 0; f < ca.features.size(); ++f) {
        ASSERT_DOUBLE_EQ(cached[f],
                         featureSimilarity(ca.features[f], ca.objects, cb.features[f], cb.objects,
                                           learner.options().feature_similarity));
      }
      ASSERT_DOUBLE_EQ(cached.back(), experienceSimilarity(ca.experiences, cb.experiences,
                                                           learner.options().shared_negative,
                                                           learner.options().distinct_positives));
    }
  }
}

// Whether the options let the pair merge apart from theta_mc (LearnerOptions::merge_span,
// merge_conflict, merge_evidence), computed here from the categories alone.
bool mayMerge(const Learner& learner, CategoryId i, CategoryId j) {
  const LearnerOptions& options = learner.options();
  const auto& a = learner.findCategory(i)->experiences;
  const auto& b = learner.findCategory(j)->experiences;
  bool conflict = false, a_positive = false, b_positive = false, shared = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    conflict |= contradicts(a[k], b[k]);
    a_positive |= a[k] == Experience::Positive;
    b_positive |= b[k] == Experience::Positive;
    shared |= a[k] == Experience::Positive && b[k] == Experience::Positive;
  }
  // A category without any experience waits for its first reward (untried_merge = wait, D57).
  auto untried = [](const std::vector<Experience>& experiences) {
    return std::all_of(experiences.begin(), experiences.end(),
                       [](Experience e) { return e == Experience::None; });
  };
  if (options.untried_merge == UntriedMerge::Wait && (untried(a) || untried(b))) return false;
  // With every other action failed, the one left untried counts as good (implied_positive =
  // conflicts, D58): a pair whose failures point to different actions does not merge.
  if (options.implied_positive == ImpliedPositive::Conflicts && a.size() > 1) {
    auto implied = [](const std::vector<Experience>& experiences, std::size_t k) {
      if (experiences[k] != Experience::None) return experiences[k];
      for (std::size_t other = 0; other < experiences.size(); ++other) {
        if (other != k && experiences[other] != Experience::Negative) return Experience::None;
      }
      return Experience::Positive;
    };
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Experience x = implied(a, k), y = implied(b, k);
      if (contradicts(x, y)) return false;
    }
  }
  if (options.merge_span == MergeSpan::OneFeature) {
    const auto values = learner.attributeSimilarities(i, j);
    const auto differing =
        std::count_if(values.begin(), values.end() - 1, [](double value) { return value <= 0.0; });
    if (differing > 1) return false;
  }
  if (options.merge_evidence == MergeEvidence::SharedPositive && !shared) {
    if (a_positive && b_positive) return false;
    const auto alike = [&](CategoryId x, CategoryId y) {
      const auto values = learner.attributeSimilarities(x, y);
      const auto weights = learner.weights();
      double sum = 0.0, total = 0.0;
      for (std::size_t f = 0; f + 1 < values.size(); ++f) {
        sum += weights[f] * values[f];
        total += weights[f];
      }
      return total > 0.0 ? sum / total : 0.0;
    };
    const double pair = alike(i, j);
    if (pair < options.theta_mn) return false;
    // feature_merge = nearest: a side without a positive action joins only what it is most
    // alike to.
    const auto nearest = [&](CategoryId joining) {
      for (CategoryId other : learner.categoryIds()) {
        if (other != joining && alike(joining, other) > pair) return false;
      }
      return true;
    };
    if (options.feature_merge == FeatureMerge::Nearest &&
        ((!a_positive && !nearest(i)) || (!b_positive && !nearest(j)))) {
      return false;
    }
  }
  if (options.merge_evidence == MergeEvidence::SamePositives &&
      (a_positive != b_positive || (a_positive && !shared))) {
    return false;
  }
  if (options.merge_evidence == MergeEvidence::OnePositive && !a_positive && !b_positive) {
    return false;
  }
  switch (options.merge_conflict) {
    case MergeConflict::KeepLarger:
      return true;
    case MergeConflict::Refuse:
      return !conflict;
    case MergeConflict::RefuseDistinct:
      return !conflict && !(a_positive && b_positive && !shared);
  }
  return true;
}

// After a reward, the merge loop has run: no pair it may merge reaches theta_mc. With
// merge_check = touched (and bounded in a large graph) that holds for the pairs of a category
// the step created or changed;
// `home` is the object's category when the step touched it, else kNoCategory.
void checkNoMergeLeft(const Learner& learner, CategoryId home) {
  const auto ids = learner.categoryIds();
  const bool all_pairs = learner.options().merge_check == MergeCheck::AllPairs ||
                         (learner.options().merge_check == MergeCheck::Bounded &&
                          ids.size() <= kMergeCheckAllPairsUpTo);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      if (!all_pairs && ids[i] != home && ids[j] != home) continue;
      if (learner.similarity(ids[i], ids[j]) < learner.activeOptions().theta_mc) continue;
      ASSERT_FALSE(mayMerge(learner, ids[i], ids[j]))
          << "categories " << ids[i] << " and " << ids[j] << " should merge";
    }
  }
}

// Runs one stream; with `check`, asserts the invariants after every perceive and reward.
void runStream(const StreamSetup& setup, int steps, bool check, std::vector<Decision>& decisions) {
  static const ActionId kCorrect[6] = {1, 1, 2, 0, 0, 0};
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    setup.options, setup.seed)
                        .value();
  Rng stream(Rng::derive(setup.seed, 1));
  // The objects the categories hold: every object perceived, but a world change that restarts
  // the categories leaves only the object that showed it.
  std::uint64_t held = 0;
  const bool restarts = setup.options.world_change == WorldChange::ForgetAll &&
                        setup.options.world_change_categories == WorldChangeCategories::Restart;
  for (int step = 0; step < steps; ++step) {
    const int type = static_cast<int>(stream.uniformIndex(6));
    const auto object = drawObject(stream, type, setup.uncertain);
    // Whether a known category admits the object, by the fit test alone: the learner then
    // takes one of them rather than founding a category (its fit boxes only skip the others).
    bool admitted = false;
    if (check) {
      std::vector<std::uint32_t> vectors(learner.schema().featureCount());
      const bool any_combination = setup.options.fit_test == FitTest::JointFirst;
      for (const CategoryId id : learner.categoryIds()) {
        admitted |= fittingVectors(*learner.findCategory(id), learner.schema(), object, vectors,
                                   any_combination)
                        .has_value();
      }
    }
    const Decision decision = learner.perceive(object).value();
    decisions.push_back(decision);
    if (check) {
      ASSERT_TRUE(fits(*learner.findCategory(decision.category), learner.schema(), object));
      ASSERT_EQ(decision.new_category, !admitted);
    }
    Reward reward = Reward::Neutral;
    if (setup.consistent_rewards) {
      reward = decision.action == kCorrect[type] ? Reward::Positive : Reward::Negative;
    } else {
      reward = static_cast<Reward>(stream.uniformIndex(3));
    }
    const RewardSummary summary = learner.reward(decision, reward).value();
    ++held;
    for (const Event& event : learner.lastEvents()) {
      if (event.kind == Event::Kind::WorldChanged && restarts) held = 1;
      // A faded category forgets its objects.
      if (event.kind == Event::Kind::Faded) held -= static_cast<std::uint64_t>(event.amount);
    }
    if (check) {
      const Category* home = learner.findCategory(summary.object_category);
      ASSERT_NE(home, nullptr);
      ASSERT_TRUE(fits(*home, learner.schema(), object));
      checkInvariants(learner, held);
      // Whatever the learner holds, its own state restores: a store can always reopen it.
      if (step % 10 == 9) {
        const auto restored = Learner::fromState(learner.state());
        ASSERT_TRUE(restored.ok()) << restored.error().message;
      }
      const bool touched =
          decision.new_category || summary.experience_changed || summary.merges > 0;
      checkNoMergeLeft(learner, touched ? summary.object_category : kNoCategory);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

std::vector<Decision> decisionsOf(const StreamSetup& setup, int steps) {
  std::vector<Decision> decisions;
  runStream(setup, steps, false, decisions);
  return decisions;
}

TEST(LearnerProperties, InvariantsHoldOnRandomStreams) {
  Rng rng(2024);
  for (int run = 0; run < 60; ++run) {
    StreamSetup setup{randomOptions(rng), rng.bernoulli(0.5), rng.bernoulli(0.6),
                      rng.uniformIndex(1u << 30)};
    SCOPED_TRACE("run " + std::to_string(run) + " seed " + std::to_string(setup.seed));
    std::vector<Decision> decisions;
    runStream(setup, 120, true, decisions);
    if (HasFatalFailure()) return;
  }
}

TEST(LearnerProperties, SameSeedSameRun) {
  Rng rng(77);
  for (int run = 0; run < 10; ++run) {
    StreamSetup setup{randomOptions(rng), true, true, rng.uniformIndex(1u << 30)};
    EXPECT_EQ(decisionsOf(setup, 150), decisionsOf(setup, 150));
  }
}

TEST(LearnerProperties, CopyIsIndependentAndBehavesIdentically) {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 5)
                        .value();
  Rng stream(5);
  for (int i = 0; i < 40; ++i) {
    const auto object = drawObject(stream, static_cast<int>(stream.uniformIndex(6)), true);
    const Decision d = learner.perceive(object).value();
    ASSERT_TRUE(learner.reward(d, Reward::Negative).ok());
  }
  Learner copy = learner;
  EXPECT_EQ(snapshot(copy), snapshot(learner));
  const auto object = drawObject(stream, 2, true);
  const Decision a = learner.perceive(object).value();
  const Decision b = copy.perceive(object).value();
  EXPECT_EQ(a, b);
  ASSERT_TRUE(learner.reward(a, Reward::Positive).ok());
  EXPECT_NE(snapshot(copy), snapshot(learner));
}

TEST(LearnerProperties, CopyOutlivesTheOriginal) {
  // A copy's cached similarities are its own: copied at any point, a decision awaiting its
  // reward too, it goes on as the original would have, after the original has moved on and is
  // gone (AddressSanitizer checks that nothing of the original is read).
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 8)
                        .value();
  Rng stream(8);
  for (int at = 0; at < 60; ++at) {
    const auto object = drawObject(stream, static_cast<int>(stream.uniformIndex(6)), true);
    const Decision d = learner.perceive(object).value();
    const Reward reward = at % 3 == 0 ? Reward::Negative : Reward::Positive;
    auto original = std::make_optional<Learner>(learner);
    Learner copy = *original;
    Learner twin = *original;  // stays beside the copy, as the original was
    Rng moves(static_cast<std::uint64_t>(at) + 100);
    ASSERT_TRUE(original->reward(d, Reward::Negative).ok());
    for (int i = 0; i < 3; ++i) {
      const auto other = drawObject(moves, static_cast<int>(moves.uniformIndex(6)), true);
      const Decision o = original->perceive(other).value();
      ASSERT_TRUE(original->reward(o, Reward::Negative).ok());
    }
    original.reset();
    ASSERT_TRUE(copy.reward(d, reward).ok());
    ASSERT_TRUE(twin.reward(d, reward).ok());
    ASSERT_EQ(snapshot(copy), snapshot(twin)) << "copied at step " << at;
    ASSERT_TRUE(learner.reward(d, reward).ok());
  }
}

}  // namespace
}  // namespace hybridcat::knowledge
