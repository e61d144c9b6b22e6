#include "task_schema.h"

#include "hybridcat/eval/wcst/cards.h"

namespace hybridcat::cli {

Result<std::pair<Schema, ActionSet>> taskSchema(const std::string& name) {
  if (name == "sorting") {
    return std::pair{Schema::sortingScenario(), ActionSet::sortingScenario()};
  }
  if (name == "wcst") return std::pair{eval::wcst::cardSchema(), eval::wcst::pileActions()};
  return Error{ErrorCode::InvalidArgument,
               "unknown task '" + name + "' (known: sorting, wcst; or give --stream)"};
}

}  // namespace hybridcat::cli
