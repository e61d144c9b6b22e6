// Learner::state() and Learner::fromState(): the learner's knowledge as plain values.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "learner_impl.h"

namespace hybridcat::knowledge {
namespace {

Error damaged(const std::string& what) {
  return Error{ErrorCode::InvalidInput, "knowledge state: " + what};
}

// Checks the reward estimates (D53): each counted one of its experience's sign, in [-1, 1].
std::string estimateProblem(const Category& c, std::size_t actions) {
  // Empty: none counted, as knowledge written without estimates has it.
  if (!c.estimates.empty() && c.estimates.size() != actions) {
    return "has the wrong number of reward estimates";
  }
  if (c.rewarded.size() != c.estimates.size()) return "has estimates without their counts";
  for (std::size_t a = 0; a < c.rewarded.size(); ++a) {
    if (c.rewarded[a] == 0) continue;
    const double e = c.estimates[a];
    if (!(e >= -1.0 && e <= 1.0)) return "has a reward estimate outside [-1, 1]";
    const bool agrees = (c.experiences[a] == Experience::Positive && e > 0.0) ||
                        (c.experiences[a] == Experience::Negative && e < 0.0) ||
                        (c.experiences[a] == Experience::Neutral && e == 0.0);
    if (!agrees) return "has a reward estimate of another sign than its experience";
  }
  return {};
}

// Checks one category against the schema and actions; empty when it is sound.
std::string categoryProblem(const Category& c, const Schema& schema, std::size_t actions) {
  if (c.objects <= 0) return "holds no objects";
  if (c.features.size() != schema.featureCount()) return "has the wrong number of features";
  if (c.experiences.size() != actions) return "has the wrong number of experiences";
  if (c.contradictions.size() != actions) return "has the wrong number of contradiction counts";
  // Empty: none (fromState() fills them in), as knowledge written without lapses has it.
  if (!c.confirmations.empty() && c.confirmations.size() != actions) {
    return "has the wrong number of confirmation counts";
  }
  if (!c.doubted.empty() && c.doubted.size() != actions) return "has the wrong number of doubts";
  for (std::size_t a = 0; a < c.doubted.size(); ++a) {
    if (c.doubted[a] > 1) return "has a doubt other than 0 or 1";
    if (c.doubted[a] == 1 && c.experiences[a] != Experience::Positive &&
        c.experiences[a] != Experience::Negative) {
      return "doubts a reward against no experience";
    }
  }
  if (auto problem = estimateProblem(c, actions); !problem.empty()) return problem;
  for (std::size_t f = 0; f < c.features.size(); ++f) {
    if (c.features[f].empty()) return "has no vector for feature " + schema.feature(f).name;
    std::int64_t counted = 0;
    for (const IntervalVector& v : c.features[f]) {
      if (v.bounds.size() != schema.width(f)) return "has a vector of the wrong length";
      if (v.count <= 0) return "has a vector with no objects";
      counted += v.count;
      for (const Interval& i : v.bounds) {
        if (!(i.lower >= 0.0 && i.upper <= 1.0 && i.lower <= i.upper)) {
          return "has an interval outside [0, 1] or reversed";
        }
      }
    }
    if (counted != c.objects) return "counts do not add up to its objects";
  }
  if (c.joints.empty()) return {};
  // The joints split the objects among combinations of the vectors: each vector holds exactly
  // the objects of the joints that name it.
  std::vector<std::vector<std::int64_t>> named(c.features.size());
  for (std::size_t f = 0; f < c.features.size(); ++f) named[f].assign(c.features[f].size(), 0);
  std::int64_t joined = 0;
  for (std::size_t k = 0; k < c.joints.size(); ++k) {
    const JointVector& joint = c.joints[k];
    if (joint.vectors.size() != c.features.size()) return "has a joint of the wrong length";
    if (joint.count <= 0) return "has a joint with no objects";
    if (!joint.agreed.empty() && joint.agreed.size() != actions) {
      return "has a joint with the wrong number of agreement counts";
    }
    if (!joint.doubted.empty() && joint.doubted.size() != actions) {
      return "has a joint with the wrong number of doubts";
    }
    if (!joint.overturned.empty() && joint.overturned.size() != actions) {
      return "has a joint with the wrong number of overturned counts";
    }
    for (std::size_t a = 0; a < joint.overturned.size(); ++a) {
      // What a negative experience overturned (D65); the experience must be that negative.
      if (joint.overturned[a] > 1) return "has a joint with an overturned mark other than 0 or 1";
      if (joint.overturned[a] == 1 &&
          (a >= c.experiences.size() || c.experiences[a] != Experience::Negative)) {
        return "has a joint that marks an overturned experience its category does not hold";
      }
    }
    for (std::size_t a = 0; a < joint.doubted.size(); ++a) {
      if (joint.doubted[a] > 1) return "has a joint with a doubt other than 0 or 1";
      // A kind holds a doubt only while its category does (D64).
      if (joint.doubted[a] == 1 && (a >= c.doubted.size() || c.doubted[a] != 1)) {
        return "has a joint that doubts a reward its category does not";
      }
    }
    for (std::size_t other = 0; other < k; ++other) {
      if (c.joints[other].vectors == joint.vectors) return "has a joint twice";
    }
    for (std::size_t f = 0; f < c.features.size(); ++f) {
      if (joint.vectors[f] >= c.features[f].size()) return "has a joint of no known vector";
      named[f][joint.vectors[f]] += joint.count;
    }
    joined += joint.count;
  }
  if (joined != c.objects) return "joint counts do not add up to its objects";
  for (std::size_t f = 0; f < c.features.size(); ++f) {
    for (std::size_t v = 0; v < c.features[f].size(); ++v) {
      if (named[f][v] != c.features[f][v].count) return "joint counts do not match its vectors";
    }
  }
  return {};
}

}  // namespace

LearnerState Learner::state() const {
  LearnerState s = stateWithoutCategories();
  for (CategoryId id : categoryIds()) s.categories.push_back(*findCategory(id));
  return s;
}

LearnerState Learner::stateWithoutCategories() const {
  const Impl& m = *impl_;
  LearnerState s{m.schema, m.actions, m.options, {}, m.step, m.next_id, {}, {}, {}, 0.0};
  s.weights.assign(m.weights.values().begin(), m.weights.values().end());
  std::ostringstream rng;
  rng << m.rng.engine();
  s.rng = rng.str();
  if (std::any_of(m.hypothesis_scores.begin(), m.hypothesis_scores.end(),
                  [](double score) { return score != 0.0; })) {
    s.hypothesis_scores = m.hypothesis_scores;
  }
  s.change_evidence = m.change_evidence;
  s.world_changes = m.world_changes;
  s.volatility_evidence = m.volatility_evidence;
  s.rewards_heard = m.rewards_heard;
  s.lapses_seen = m.lapses_seen;
  s.last_surprised = m.last_surprised;
  return s;
}

Result<Learner> Learner::fromState(LearnerState state) {
  if (auto error = state.options.validate()) return *error;
  auto created = create(state.schema, state.actions, state.options, 0);
  if (!created) return created.error();
  Learner learner = std::move(*created);
  Impl& m = *learner.impl_;
  if (!m.weights.assign(state.weights)) {
    return damaged("the weights must be " + std::to_string(m.weights.size()) +
                   " values >= 0 summing to " + std::to_string(m.weights.size()));
  }
  std::istringstream rng(state.rng);
  rng >> m.rng.engine();
  if (!rng) return damaged("the random engine state is unreadable");
  // A step founds at most two categories (the object's, and one split or relearned off on its
  // reward); the check also keeps a damaged next_id from sizing the id table (8 bytes per id).
  if (state.next_id < 1 || (state.next_id - 1) / 2 > state.step) {
    return damaged("next_id " + std::to_string(state.next_id) +
                   " is more than two categories per " + "object perceived (step " +
                   std::to_string(state.step) + ")");
  }
  CategoryId previous = kNoCategory;
  for (const Category& category : state.categories) {
    if (category.id <= previous || category.id >= state.next_id) {
      return damaged("category ids must increase and stay below next_id");
    }
    previous = category.id;
    if (auto problem = categoryProblem(category, m.schema, m.actions.size()); !problem.empty()) {
      return damaged("category " + std::to_string(category.id) + " " + problem);
    }
    if (category.first_seen > category.last_seen || category.last_seen > state.step) {
      return damaged("category " + std::to_string(category.id) +
                     " was first seen after its latest object, or after the latest step");
    }
  }
  // Knowledge from before decay, or learnt without it: its categories count as seen now, so
  // that each is given its full time.
  if (state.options.decay != Decay::Off) {
    for (Category& category : state.categories) {
      if (category.last_seen != 0) continue;
      category.first_seen = state.step;
      category.last_seen = state.step;
    }
  }
  // Knowledge learnt with joints, restored with the paper's fit test (`replay --config
  // reference` after an import): that test keeps none, and with them it would be stricter.
  if (state.options.fit_test == FitTest::PerFeature) {
    for (Category& category : state.categories) category.joints.clear();
  }
  std::int64_t objects = 0;
  for (const Category& category : state.categories) objects += category.objects;
  if (static_cast<std::uint64_t>(objects) > state.step) {
    return damaged("the categories hold more objects than were perceived");
  }
  if (!state.hypothesis_scores.empty()) {
    if (state.hypothesis_scores.size() != m.hypothesis_scores.size()) {
      return damaged("there must be " + std::to_string(m.hypothesis_scores.size()) +
                     " hypothesis scores, one per set of features the learner weighs");
    }
    for (double score : state.hypothesis_scores) {
      if (!(score <= 0.0) || !std::isfinite(score)) {
        return damaged("a hypothesis score must be a finite log-likelihood, <= 0");
      }
    }
    m.hypothesis_scores = state.hypothesis_scores;
  }
  if (!(state.change_evidence >= 0.0) || !std::isfinite(state.change_evidence)) {
    return damaged("the change evidence must be finite and >= 0");
  }
  m.change_evidence = state.change_evidence;
  if (!std::isfinite(state.volatility_evidence)) {
    return damaged("the volatility evidence must be finite");
  }
  m.world_changes = state.world_changes;
  m.volatility_evidence = state.volatility_evidence;
  if (state.lapses_seen > state.rewards_heard) {
    return damaged("more lapses seen than rewards heard");
  }
  m.rewards_heard = state.rewards_heard;
  m.lapses_seen = state.lapses_seen;
  if (state.last_surprised >= state.next_id) {
    return damaged("last_surprised " + std::to_string(state.last_surprised) +
                   " names a category that was never founded (next_id " +
                   std::to_string(state.next_id) + ")");
  }
  m.last_surprised = state.last_surprised;
  m.updatePlasticity();
  m.step = state.step;
  m.next_id = state.next_id;
  m.slot_of_id.assign(state.next_id, kNoSlot);
  m.cache.reserve(state.categories.size());
  for (Category& category : state.categories) {
    category.confirmations.resize(m.actions.size(), 0);
    category.doubted.resize(m.actions.size(), 0);
    category.estimates.resize(m.actions.size(), 0.0);
    category.rewarded.resize(m.actions.size(), 0);
    m.slot_of_id[category.id] = m.slots.size();
    m.by_age.push_back(m.slots.size());
    m.slots.push_back(std::move(category));
    m.alive.push_back(1);
    m.is_dirty.push_back(0);
  }
  for (std::size_t slot = 0; slot < m.slots.size(); ++slot) {
    m.updateFitBox(slot);
    m.updateContent(slot);
  }
  // The similarities are computed as steps read them (detail::SimilarityCache).
  return learner;
}

}  // namespace hybridcat::knowledge
