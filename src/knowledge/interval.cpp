#include "hybridcat/knowledge/interval.h"

#include <algorithm>
#include <cassert>

namespace hybridcat::knowledge {

double Interval::gap(const Interval& other) const {
  return std::max(0.0, std::max(lower, other.lower) - std::min(upper, other.upper));
}

IntervalVector IntervalVector::point(std::span<const double> values) {
  IntervalVector vector;
  vector.bounds.reserve(values.size());
  for (double v : values) vector.bounds.push_back({v, v});
  vector.count = 1;
  return vector;
}

bool IntervalVector::contains(std::span<const double> values) const {
  assert(values.size() == bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (!bounds[i].contains(values[i])) return false;
  }
  return true;
}

double IntervalVector::width() const {
  double sum = 0.0;
  for (const Interval& interval : bounds) sum += interval.width();
  return sum;
}

void IntervalVector::absorb(const IntervalVector& other) {
  assert(other.bounds.size() == bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    bounds[i].lower = std::min(bounds[i].lower, other.bounds[i].lower);
    bounds[i].upper = std::max(bounds[i].upper, other.bounds[i].upper);
  }
  count += other.count;
}

double intervalDistance(std::span<const Interval> a, std::span<const Interval> b) {
  assert(a.size() == b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i].gap(b[i]);
  return sum;
}

}  // namespace hybridcat::knowledge
