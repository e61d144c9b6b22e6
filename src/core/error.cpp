#include "hybridcat/core/error.h"

#include "hybridcat/core/enum_names.h"

namespace hybridcat {
namespace {

constexpr EnumNames<ErrorCode, 6> kErrorCodeNames{
    "error code",
    {{{ErrorCode::InvalidArgument, "invalid-argument"},
      {ErrorCode::InvalidInput, "invalid-input"},
      {ErrorCode::ParseError, "parse-error"},
      {ErrorCode::IoError, "io-error"},
      {ErrorCode::Unsupported, "unsupported"},
      {ErrorCode::NoObject, "no-object"}}}};

}  // namespace

const EnumNames<ErrorCode, 6>& enumNames(ErrorCode) { return kErrorCodeNames; }

std::string_view toString(ErrorCode code) { return kErrorCodeNames.name(code); }

}  // namespace hybridcat
