#include "hybridcat/core/error.h"

namespace hybridcat {

std::string_view toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument:
      return "invalid-argument";
    case ErrorCode::InvalidInput:
      return "invalid-input";
    case ErrorCode::ParseError:
      return "parse-error";
    case ErrorCode::IoError:
      return "io-error";
    case ErrorCode::Unsupported:
      return "unsupported";
    case ErrorCode::NoObject:
      return "no-object";
  }
  return "unknown";
}

}  // namespace hybridcat
