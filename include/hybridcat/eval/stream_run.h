#pragma once

#include <cstdint>
#include <span>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::knowledge {
class Learner;
}

namespace hybridcat::eval {

/// Runs a fresh learner over a stream: each object is perceived, its action rewarded as the
/// item says (rewardOf(): +1 for the correct action, -1 for any other, unless the item grades
/// them; wrong actions are those other than the correct one), and the learner's events are
/// followed to measure when the desired categories form. `seed` seeds the learner. Where
/// `flipped` (one flag per object, or empty) holds 1, the supervisor gives the reward turned
/// round, -r for r (flippedRewards()); wrong actions are still those against each item's correct
/// action. Objects seen in a wrong color (sorting::isMiscolored()) are left out of the desired
/// partition: whatever category they went to, it is not wrong for the colour they showed.
Result<RunRecord> runStream(const ObjectStream& stream,
                            const knowledge::LearnerOptions& options,
                            std::uint64_t seed,
                            std::span<const char> flipped = {});

/// runStream() with a given learner, which may know categories already (a task that starts
/// from another's, knowledge::transferredState()) and is left as the run leaves it. Only the
/// objects of this run are tracked: the desired partition is that of the stream's objects.
/// The record's seed is left 0.
Result<RunRecord> runStreamWith(knowledge::Learner& learner,
                                const ObjectStream& stream,
                                std::span<const char> flipped = {});

}  // namespace hybridcat::eval
