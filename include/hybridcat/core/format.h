#pragma once

#include <string>

namespace hybridcat {

/// Formats a number for people: whole numbers (also those whole after rounding to `digits`)
/// without decimals, others with `digits` decimals; infinity as "never", NaN as "-".
std::string formatNumber(double value, int digits = 1);

}  // namespace hybridcat
