#include "name_rules.h"

#include <cctype>

namespace hybridcat::detail {

std::string nameProblem(std::string_view name, bool forbid_underscore) {
  if (name.empty()) return "is empty";
  for (char c : name) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '"') {
      return "contains a separator or white space";
    }
    if (forbid_underscore && c == '_') return "contains '_'";
  }
  return {};
}

}  // namespace hybridcat::detail
