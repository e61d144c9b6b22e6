#pragma once

#include <string>
#include <string_view>

namespace hybridcat::detail {

/// Empty string when `name` may be used as a feature, characteristic or action name;
/// otherwise why not. Names end up in CSV headers and tables, so separators and white space
/// are refused; `forbid_underscore` because a CSV column is `<feature>_<characteristic>`.
std::string nameProblem(std::string_view name, bool forbid_underscore);

}  // namespace hybridcat::detail
