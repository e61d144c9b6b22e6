#pragma once

#include <cstddef>
#include <vector>

namespace hybridcat::eval {

/// Median and 10th/90th percentile of a sample (linear interpolation between order statistics,
/// as R's type 7). Infinite values are allowed and sort last, so a percentile that falls among
/// runs that never reached a state is itself infinite.
struct Percentiles {
  double median = 0.0;
  double p10 = 0.0;
  double p90 = 0.0;
  std::size_t count = 0;

  bool operator==(const Percentiles&) const = default;
};

/// The q-quantile (q in [0, 1]) of `values`; 0 for an empty sample.
double quantile(std::vector<double> values, double q);

Percentiles percentiles(const std::vector<double>& values);

}  // namespace hybridcat::eval
