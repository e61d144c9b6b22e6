#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/render/scene.h"

namespace hybridcat::render {

/// How an object of a table scene was placed relative to those drawn before it.
enum class Placement {
  Apart,     ///< a gap from every other object
  Touching,  ///< against one object, their outlines meeting
  Occluding  ///< partly over one object, hiding some of it
};
std::string_view toString(Placement placement);
const EnumNames<Placement, 3>& enumNames(Placement);

/// A table with several objects: what multi-object perception is measured on.
struct TableSceneOptions {
  /// Image size, palette, hard cases and JPEG as for one object; min_size and max_size give
  /// each object's diameter as a fraction of the shorter side.
  SceneOptions scene{.min_size = 0.12, .max_size = 0.3};
  int min_objects = 1;  ///< >= 1
  int max_objects = 8;  ///< >= min_objects, <= 16
  /// Probability that an object after the first is placed against one already there, and
  /// that it is placed partly over one (tried first). Placements that do not fit fall back to
  /// Apart.
  double touching_rate = 0.25;
  double occluding_rate = 0.15;
  /// An occluded object keeps at least 1 - max_hidden of its area visible, in (0, 0.6].
  double max_hidden = 0.3;
  /// Also draw objects of ColorClass::Other.
  bool with_other = false;

  std::optional<Error> validate() const;
};

/// Everything drawn for one table scene; renderTableScene() turns it into pixels.
struct TableSceneSpec {
  /// Background, light and camera (see renderObjects()).
  SceneSpec table;
  /// In drawing order: later objects lie over earlier ones.
  std::vector<SceneSpec> objects;
  std::vector<Placement> placements;
};

/// Draws a table scene: the number of objects uniform in [min_objects, max_objects] (fewer
/// when no free place is found for one), each of a uniform kind and color.
TableSceneSpec randomTableScene(const TableSceneOptions& options, Rng& rng);

/// Scene `index` of the table set with seed `seed`: drawn from Rng::derive(seed, index), so
/// any scene can be rendered alone and in any order with the same pixels.
TableSceneSpec tableDatasetScene(std::uint64_t seed,
                                 std::size_t index,
                                 const TableSceneOptions& options);

RenderedObjects renderTableScene(const TableSceneSpec& spec);

}  // namespace hybridcat::render
