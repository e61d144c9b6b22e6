#include "hybridcat/knowledge/weights.h"

#include <algorithm>
#include <cmath>

namespace hybridcat::knowledge {

double Weights::decrease(std::size_t attribute, double delta) {
  const double moved = std::min(delta, values_[attribute]);
  if (moved <= 0.0 || values_.size() < 2) return 0.0;
  const double share = moved / static_cast<double>(values_.size() - 1);
  for (std::size_t i = 0; i < values_.size(); ++i) {
    values_[i] += (i == attribute) ? -moved : share;
  }
  // Rounding may leave a tiny negative remainder where the whole weight was moved.
  values_[attribute] = std::max(0.0, values_[attribute]);
  return moved;
}

bool Weights::assign(std::span<const double> values) {
  if (values.size() != values_.size()) return false;
  double sum = 0.0;
  for (double v : values) {
    if (!(v >= 0.0) || !std::isfinite(v)) return false;
    sum += v;
  }
  if (std::abs(sum - total()) > 1e-9 * total()) return false;
  values_.assign(values.begin(), values.end());
  return true;
}

}  // namespace hybridcat::knowledge
