#include "hybridcat/core/format.h"

#include <cmath>
#include <cstdio>

namespace hybridcat {

std::string formatNumber(double value, int digits) {
  if (std::isinf(value)) return "never";
  if (std::isnan(value)) return "-";
  char buffer[64];
  // Whole numbers print without decimals, also when they are whole only after rounding to
  // `digits` (100 * 0.58 is 57.99999999999999: "58", not "58.0").
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(value * scale) / scale;
  if (rounded == std::round(rounded) && std::abs(value) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", rounded + 0.0);  // + 0.0: no "-0"
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  }
  return buffer;
}

}  // namespace hybridcat
