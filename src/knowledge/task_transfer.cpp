// transferredState(): a new task's knowledge, from the categories another task formed.

#include "hybridcat/knowledge/task_transfer.h"

#include <algorithm>

#include "hybridcat/knowledge/learner.h"

namespace hybridcat::knowledge {

namespace {
constexpr EnumNames<TransferWeights, kTransferWeightsCount> kTransferWeightsNames{
    "transfer weights", {{{TransferWeights::Reset, "reset"}, {TransferWeights::Keep, "keep"}}}};
constexpr EnumNames<TransferCategories, kTransferCategoriesCount> kTransferCategoriesNames{
    "transfer categories",
    {{{TransferCategories::AsFormed, "as-formed"},
      {TransferCategories::Combinations, "combinations"}}}};

// A category without experiences for `action_count` actions, its id and objects still unset.
Category emptyCategory(const Category& from, std::size_t action_count) {
  Category category;
  category.experiences.assign(action_count, Experience::None);
  category.contradictions.assign(action_count, 0);
  category.confirmations.assign(action_count, 0);
  category.doubted.assign(action_count, 0);
  category.estimates.assign(action_count, 0.0);
  category.rewarded.assign(action_count, 0);
  category.first_seen = from.first_seen;
  category.last_seen = from.last_seen;
  return category;
}

}  // namespace

const EnumNames<TransferCategories, kTransferCategoriesCount>& enumNames(TransferCategories) {
  return kTransferCategoriesNames;
}

std::string_view toString(TransferCategories categories) {
  return kTransferCategoriesNames.name(categories);
}

const EnumNames<TransferWeights, kTransferWeightsCount>& enumNames(TransferWeights) {
  return kTransferWeightsNames;
}

std::string_view toString(TransferWeights weights) { return kTransferWeightsNames.name(weights); }

Result<LearnerState> transferredState(const LearnerState& source,
                                      ActionSet actions,
                                      TransferOptions options,
                                      std::uint64_t seed) {
  if (actions.size() == 0) {
    return Error{ErrorCode::InvalidArgument, "transfer: the new task needs at least one action"};
  }
  // A damaged source is refused with what is wrong, before its categories are taken apart.
  if (auto checked = Learner::fromState(source); !checked) return checked.error();
  // A fresh learner of the new task gives every per-task part its starting value.
  auto fresh = Learner::create(source.schema, std::move(actions), source.options, seed);
  if (!fresh) return fresh.error();
  LearnerState state = fresh->state();
  state.step = source.step;
  state.next_id = source.next_id;
  if (options.weights == TransferWeights::Keep && source.weights.size() == state.weights.size()) {
    // The feature weights sum to their count with the experience weight at 1 (Weights).
    state.weights = source.weights;
    double features = 0.0;
    for (std::size_t i = 0; i + 1 < state.weights.size(); ++i) features += state.weights[i];
    const double target = static_cast<double>(state.weights.size() - 1);
    for (std::size_t i = 0; i + 1 < state.weights.size(); ++i) {
      state.weights[i] = features > 0.0 ? state.weights[i] * target / features : 1.0;
    }
    state.weights.back() = 1.0;
  }
  const std::size_t action_count = state.actions.size();
  state.categories.reserve(source.categories.size());
  for (const Category& from : source.categories) {
    if (options.categories == TransferCategories::AsFormed || from.joints.size() < 2) {
      Category category = emptyCategory(from, action_count);
      category.id = from.id;
      category.features = from.features;
      category.objects = from.objects;
      for (const JointVector& joint : from.joints) {
        category.joints.push_back({joint.vectors, joint.count, {}});
      }
      state.categories.push_back(std::move(category));
      continue;
    }
    // One category per combination, the first keeping the id: each holds its joint's vectors
    // alone, counted with the joint's objects.
    for (std::size_t k = 0; k < from.joints.size(); ++k) {
      const JointVector& joint = from.joints[k];
      Category category = emptyCategory(from, action_count);
      category.id = k == 0 ? from.id : state.next_id++;
      category.objects = joint.count;
      category.features.resize(from.features.size());
      for (std::size_t f = 0; f < from.features.size(); ++f) {
        IntervalVector vector = from.features[f][joint.vectors[f]];
        vector.count = joint.count;
        category.features[f].push_back(std::move(vector));
      }
      category.joints.push_back(
          {std::vector<std::uint32_t>(from.features.size(), 0), joint.count, {}});
      state.categories.push_back(std::move(category));
    }
  }
  // Ids must increase in the order of the categories, as a learner keeps them.
  std::sort(state.categories.begin(), state.categories.end(),
            [](const Category& a, const Category& b) { return a.id < b.id; });
  // A learner founds at most two categories per object, and its state is checked against that
  // (Learner::fromState()): where the combinations' new ids would pass it, the categories are
  // numbered anew from 1, in the same order.
  if ((state.next_id - 1) / 2 > state.step) {
    CategoryId next = 1;
    for (Category& category : state.categories) category.id = next++;
    state.next_id = next;
  }
  return state;
}

}  // namespace hybridcat::knowledge
