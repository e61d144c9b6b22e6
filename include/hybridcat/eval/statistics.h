#pragma once

#include <cstddef>
#include <map>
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

/// The mean of a sample of finite values and a 95% interval for it: 1.96 standard errors
/// either side (the sample's standard deviation over the square root of its size). The
/// interval of fewer than two values is the mean alone.
struct MeanInterval {
  double mean = 0.0;
  double low = 0.0;
  double high = 0.0;
  std::size_t count = 0;

  bool operator==(const MeanInterval&) const = default;
};

MeanInterval meanInterval(const std::vector<double>& values);

/// A sample kept as how often each value occurred: the measures of runs (wrong actions, cards,
/// steps) take few distinct values, so a million runs need no more memory than fifty. Its
/// quantiles are exactly quantile() of the sample written out.
class ValueCounts {
 public:
  /// `value` may be infinite, not NaN.
  void add(double value);
  std::size_t count() const { return total_; }
  double quantile(double q) const;
  Percentiles percentiles() const;

 private:
  double orderStatistic(std::size_t index) const;  ///< the index-th smallest, from 0

  std::map<double, std::size_t> counts_;
  std::size_t total_ = 0;
};

}  // namespace hybridcat::eval
