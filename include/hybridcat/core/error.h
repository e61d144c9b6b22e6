#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hybridcat {

/// What kind of failure an Error reports. The command-line tool maps each code to an exit code.
enum class ErrorCode {
  InvalidArgument,  ///< A parameter or option is outside its documented range.
  InvalidInput,     ///< Data handed in (an object, a reward, a decision) is malformed or stale.
  ParseError,       ///< A file or stream could not be parsed; the message names line and column.
  IoError,          ///< A file could not be opened, read or written.
  Unsupported,      ///< A file comes from a newer format version or names an unknown format.
  NoObject,         ///< An image was read but holds nothing object-like to perceive.
};

/// Stable lower-case name of an error code, e.g. "invalid-argument".
std::string_view toString(ErrorCode code);
template <typename Enum, std::size_t N>
struct EnumNames;
/// The names of the codes (core/enum_names.h, which includes this header).
const EnumNames<ErrorCode, 6>& enumNames(ErrorCode);

/// A failure on real input: what went wrong, in words a user can act on.
struct Error {
  ErrorCode code = ErrorCode::InvalidArgument;
  std::string message;

  bool operator==(const Error&) const = default;
};

}  // namespace hybridcat
