#include "hybridcat/knowledge/interval.h"

#include <algorithm>
#include <cassert>

namespace hybridcat::knowledge {

IntervalVector IntervalVector::point(std::span<const double> values) {
  IntervalVector vector;
  vector.bounds.reserve(values.size());
  for (double v : values) vector.bounds.push_back({v, v});
  vector.count = 1;
  return vector;
}

void IntervalVector::absorb(const IntervalVector& other) {
  assert(other.bounds.size() == bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    bounds[i].lower = std::min(bounds[i].lower, other.bounds[i].lower);
    bounds[i].upper = std::max(bounds[i].upper, other.bounds[i].upper);
  }
  count += other.count;
}

}  // namespace hybridcat::knowledge
