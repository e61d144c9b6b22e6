#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"

namespace hybridcat::eval::sorting {

/// How an object's feature values are produced from its type's characteristics.
enum class FeatureNoise {
  Exact,       ///< one-hot: the type's characteristic 1, every other 0
  Grid,        ///< the paper's uncertain values on a 0.05 grid (docs/algorithm.md D19)
  Continuous,  ///< the true characteristic uniform in [0.55, 1], the rest split among the
               ///< others in uniformly random proportions (docs/algorithm.md D30)
};

/// Writes one feature's `width` values for the true characteristic `truth` at `out`. Exact and
/// Grid draw exactly what the sorting scenario drew before task families existed, so its
/// streams stay the same.
void drawFeatureValues(
    std::size_t truth, std::size_t width, FeatureNoise noise, Rng& rng, double* out);

/// One kind of object of a task family: its characteristic per feature, the action the
/// supervisor rewards, how often it occurs, and from which position of an order it may appear.
struct TaskType {
  std::string name;
  std::vector<std::size_t> characteristics;  ///< per feature of the family's schema
  ActionId action = 0;
  double frequency = 1.0;
  /// 0-based position of an order before which no object of this type is shown: a type that
  /// first appears late. Applied by shuffled().
  std::size_t first_position = 0;
};

/// A named sorting task: the schema, the actions and the object types with their actions. The
/// paper's example scenario is the family "sorting"; the others test what the paper's two
/// tasks do not (docs/results.md, "Task families").
struct TaskFamily {
  std::string name;
  std::string description;
  Schema schema;
  ActionSet actions;
  std::vector<TaskType> types;
};

/// Every named family, "sorting" first.
const std::vector<TaskFamily>& taskFamilies();
/// The family called `name`, or an error listing the known names.
Result<TaskFamily> findTaskFamily(std::string_view name);

/// How many objects of each type a multiset of `objects` holds: objects * f / sum(f) of each,
/// rounded by largest remainder (the earlier type on a tie). Frequencies must be >= 0, not all 0.
std::vector<std::size_t> largestRemainderCounts(const std::vector<double>& frequencies,
                                                std::size_t objects);

/// A multiset of `objects` objects of `family`, types in family order, values drawn from `rng`.
Result<ObjectStream> makeFamilyMultiset(const TaskFamily& family,
                                        std::size_t objects,
                                        FeatureNoise noise,
                                        Rng& rng);

}  // namespace hybridcat::eval::sorting
