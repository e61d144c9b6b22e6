#include "hybridcat/eval/statistics.h"

#include <algorithm>
#include <cmath>

namespace hybridcat::eval {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  if (fraction == 0.0 || values[below] == values[above]) return values[below];
  if (std::isinf(values[above])) return values[above];
  return values[below] + fraction * (values[above] - values[below]);
}

Percentiles percentiles(const std::vector<double>& values) {
  return {quantile(values, 0.5), quantile(values, 0.1), quantile(values, 0.9), values.size()};
}

MeanInterval meanInterval(const std::vector<double>& values) {
  MeanInterval interval;
  interval.count = values.size();
  if (values.empty()) return interval;
  const auto n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double value : values) sum += value;
  interval.mean = sum / n;
  interval.low = interval.high = interval.mean;
  if (values.size() < 2) return interval;
  double squares = 0.0;
  for (double value : values) squares += (value - interval.mean) * (value - interval.mean);
  const double half_width = 1.96 * std::sqrt(squares / (n - 1.0) / n);
  interval.low = interval.mean - half_width;
  interval.high = interval.mean + half_width;
  return interval;
}

void ValueCounts::add(double value) {
  ++counts_[value];
  ++total_;
}

double ValueCounts::orderStatistic(std::size_t index) const {
  std::size_t seen = 0;
  for (const auto& [value, times] : counts_) {
    seen += times;
    if (index < seen) return value;
  }
  return counts_.rbegin()->first;
}

double ValueCounts::quantile(double q) const {
  // As quantile() above, on the sorted sample that the counts stand for.
  if (total_ == 0) return 0.0;
  const double position = q * static_cast<double>(total_ - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, total_ - 1);
  const double fraction = position - static_cast<double>(below);
  const double low = orderStatistic(below);
  if (fraction == 0.0) return low;
  const double high = orderStatistic(above);
  if (low == high) return low;
  if (std::isinf(high)) return high;
  return low + fraction * (high - low);
}

Percentiles ValueCounts::percentiles() const {
  return {quantile(0.5), quantile(0.1), quantile(0.9), total_};
}

}  // namespace hybridcat::eval
