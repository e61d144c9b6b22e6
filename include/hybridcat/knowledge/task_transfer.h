#pragma once

#include <cstdint>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::knowledge {

/// What a new task takes over of the feature weights that another task's rewards adapted
/// (docs/algorithm.md, D57).
enum class TransferWeights {
  Reset,  ///< every weight 1, as a fresh learner starts: which features mattered to the other
          ///< task says nothing about which matter to this one
  Keep,   ///< the other task's weights, the experience weight reset to 1
};
inline constexpr std::size_t kTransferWeightsCount = 2;
std::string_view toString(TransferWeights weights);
const EnumNames<TransferWeights, kTransferWeightsCount>& enumNames(TransferWeights);

/// Which categories a new task starts from (docs/algorithm.md, D57).
enum class TransferCategories {
  AsFormed,      ///< the other task's categories as its rewards merged them
  Combinations,  ///< each combination of interval vectors a category's objects showed (its
                 ///< joints, fit_test = joint or joint-first) a category of its own: what the
                 ///< other task merged because it did the same with them may differ here
};
inline constexpr std::size_t kTransferCategoriesCount = 2;
std::string_view toString(TransferCategories categories);
const EnumNames<TransferCategories, kTransferCategoriesCount>& enumNames(TransferCategories);

/// How a new task starts from another's knowledge.
struct TransferOptions {
  TransferCategories categories = TransferCategories::Combinations;
  TransferWeights weights = TransferWeights::Reset;
};

/// The knowledge a new task with `actions` starts from when it transfers what another task,
/// `source`, formed (docs/algorithm.md, D57): the source's categories (or their combinations,
/// as `options` says), each with its interval vectors, objects, combinations and times seen,
/// and none of its experiences; the weights as `options` says; the source's options, step and
/// category ids (so that a category keeps its id in both tasks; the extra combinations get new
/// ones, and where those would exceed two per object perceived, every category is numbered
/// anew from 1 in the same order); a random engine seeded with
/// `seed`; and nothing the source's rewards taught of its world (hypothesis scores, change and
/// volatility evidence, lapses). Nothing of the new task's later rewards can reach the source's
/// state, which is a separate value.
Result<LearnerState> transferredState(const LearnerState& source,
                                      ActionSet actions,
                                      TransferOptions options,
                                      std::uint64_t seed);

}  // namespace hybridcat::knowledge
