#pragma once

#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::eval::sorting {

/// The rendered object of a sorting type: apples as apples, the toy blocks as blocks, each
/// in its color (paper: "Example scenario").
render::ObjectKind objectKindOf(SortingType type);
render::ColorClass colorClassOf(SortingType type);

/// How many fresh pictures of an object are taken before perception gives up on it.
inline constexpr int kImageAttempts = 5;

/// Features of one object of `type` seen through `perception`: a scene with random light,
/// pose and table is drawn from `rng`, rendered and perceived. If perception finds no object,
/// another picture is taken (as a robot would), up to kImageAttempts.
Result<std::vector<double>> perceivedFeatures(SortingType type,
                                              const vision::Perception& perception,
                                              const render::SceneOptions& scene,
                                              Rng& rng);

/// The Images variant's multiset: per object perceivedFeatures() with options.perception (by
/// default the shipped models), scenes drawn in order from `rng`, rendered and perceived on
/// `threads` threads (the result does not depend on it). A perception whose schema is not the
/// sorting scenario's is an InvalidArgument error.
Result<ObjectStream> makeImageMultiset(const SortingScenarioOptions& options,
                                       Rng& rng,
                                       std::size_t threads = 0);

/// Objects of a sorting stream whose strongest color or shape is not the one of their type
/// (a perceived green block that looks circular): the perception errors a learner cannot
/// undo, since it sees nothing else of the object.
std::size_t misperceivedCount(const ObjectStream& stream);

}  // namespace hybridcat::eval::sorting
