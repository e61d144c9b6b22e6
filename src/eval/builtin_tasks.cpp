#include "hybridcat/eval/builtin_tasks.h"

#include <string>

#include "hybridcat/eval/wcst/cards.h"

namespace hybridcat::eval {

Result<std::pair<Schema, ActionSet>> builtinTask(std::string_view name) {
  if (name == "sorting") {
    return std::pair{Schema::sortingScenario(), ActionSet::sortingScenario()};
  }
  if (name == "wcst") return std::pair{wcst::cardSchema(), wcst::pileActions()};
  std::string message = "unknown task '";
  message.append(name).append("' (known: sorting, wcst; or give --stream)");
  return Error{ErrorCode::InvalidArgument, message};
}

}  // namespace hybridcat::eval
