#pragma once

#include <cstddef>
#include <cstdint>

#include "hybridcat/render/scene.h"

namespace hybridcat::render {

/// Scene `index` of the labeled set with seed `seed`. Kinds and colors cycle so that every 16
/// consecutive scenes (20 with `with_other`, which adds objects of ColorClass::Other) hold
/// each combination once; everything else is drawn from Rng::derive(seed, index), so any
/// scene can be rendered alone, in any order or in parallel, with the same pixels.
SceneSpec datasetScene(std::uint64_t seed,
                       std::size_t index,
                       const SceneOptions& options,
                       bool with_other = false);

/// The seed of the shipped models' training set; held-out evaluation uses another one.
inline constexpr std::uint64_t kTrainingSeed = 2011;
inline constexpr std::uint64_t kHeldOutSeed = 7;

}  // namespace hybridcat::render
