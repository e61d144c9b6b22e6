#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat {

/// The names of an enum's values, in one table that both directions read: toString() and
/// parsing never disagree, and an unknown name is refused with the list of known ones.
/// `what` names the thing in messages ("variant", "agent").
template <typename Enum, std::size_t N>
struct EnumNames {
  std::string_view what;
  std::array<std::pair<Enum, std::string_view>, N> entries;

  constexpr std::string_view name(Enum value) const {
    for (const auto& [v, n] : entries) {
      if (v == value) return n;
    }
    return "?";
  }
  constexpr std::optional<Enum> find(std::string_view text) const {
    for (const auto& [v, n] : entries) {
      if (n == text) return v;
    }
    return std::nullopt;
  }
  /// "unknown variant 'x' (known: exact, uncertain, continuous, images)" for a name not in
  /// the table.
  Result<Enum> parse(std::string_view text) const {
    if (auto value = find(text)) return *value;
    std::string message = "unknown ";
    message.append(what).append(" '").append(text).append("' (known: ");
    for (std::size_t i = 0; i < N; ++i) message.append(i ? ", " : "").append(entries[i].second);
    return Error{ErrorCode::InvalidArgument, message.append(")")};
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries) out.emplace_back(entry.second);
    return out;
  }
};

/// Parses the name of any enum whose table is declared beside it as
/// `const EnumNames<E, N>& enumNames(E)` (found by argument-dependent lookup):
/// `fromString<eval::sorting::SortingVariant>("exact")`.
template <typename Enum>
auto fromString(std::string_view text) -> decltype(enumNames(Enum{}).parse(text)) {
  return enumNames(Enum{}).parse(text);
}

}  // namespace hybridcat
