#pragma once

#include <cstdint>
#include <span>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::eval {

/// Runs a fresh learner over a stream: each object is perceived, its action rewarded positive
/// when it is the item's correct action and negative otherwise, and the learner's events are
/// followed to measure when the desired categories form. `seed` seeds the learner. Where
/// `flipped` (one flag per object, or empty) holds 1, the supervisor gives the other reward
/// (flippedRewards()); wrong actions are still those against each item's correct action.
/// Objects seen in a wrong color (sorting::isMiscolored()) are left out of the desired
/// partition: whatever category they went to, it is not wrong for the colour they showed.
Result<RunRecord> runStream(const ObjectStream& stream,
                            const knowledge::LearnerOptions& options,
                            std::uint64_t seed,
                            std::span<const char> flipped = {});

}  // namespace hybridcat::eval
