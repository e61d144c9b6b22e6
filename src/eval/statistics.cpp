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

}  // namespace hybridcat::eval
