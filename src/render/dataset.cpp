#include "hybridcat/render/dataset.h"

namespace hybridcat::render {

SceneSpec datasetScene(std::uint64_t seed,
                       std::size_t index,
                       const SceneOptions& options,
                       bool with_other) {
  const std::size_t colors = with_other ? 5 : 4;
  const auto kind = static_cast<ObjectKind>(index % 4);
  const auto color = static_cast<ColorClass>((index / 4) % colors);
  Rng rng(Rng::derive(seed, index));
  return randomScene(kind, color, options, rng);
}

}  // namespace hybridcat::render
