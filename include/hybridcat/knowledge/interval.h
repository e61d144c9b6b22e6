#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

namespace hybridcat::knowledge {

// The fit test and the similarities call the small functions below per category and
// characteristic, so they are defined here, where the compiler can inline them into its loops.

/// A closed interval [lower, upper] of one characteristic's values.
struct Interval {
  double lower = 0.0;
  double upper = 0.0;

  bool contains(double value) const { return lower <= value && value <= upper; }
  double width() const { return upper - lower; }
  /// The shortest distance between the two intervals; 0 when they overlap or touch.
  double gap(const Interval& other) const {
    return std::max(0.0, std::max(lower, other.lower) - std::min(upper, other.upper));
  }

  bool operator==(const Interval&) const = default;
};

/// One feature vector of a category: an interval per characteristic, and how many of the
/// category's objects were counted in it (paper: Knowledge Representation, example graph).
struct IntervalVector {
  std::vector<Interval> bounds;
  std::int64_t count = 0;

  /// The degenerate vector [v, v] for each value, counted once.
  static IntervalVector point(std::span<const double> values);

  /// True when every value lies inside its characteristic's interval.
  bool contains(std::span<const double> values) const {
    assert(values.size() == bounds.size());
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      if (!bounds[i].contains(values[i])) return false;
    }
    return true;
  }
  /// Sum of the interval widths: smaller is more specific.
  double width() const {
    double sum = 0.0;
    for (const Interval& interval : bounds) sum += interval.width();
    return sum;
  }
  /// Widens every interval to cover `other`'s and adds its count.
  void absorb(const IntervalVector& other);

  bool operator==(const IntervalVector&) const = default;
};

/// Delta of equation 2: the sum over characteristics of the shortest distance between the two
/// intervals. Both vectors must have the same length. For vectors of percentages summing to 1
/// it lies in [0, 2].
inline double intervalDistance(std::span<const Interval> a, std::span<const Interval> b) {
  assert(a.size() == b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i].gap(b[i]);
  return sum;
}

}  // namespace hybridcat::knowledge
