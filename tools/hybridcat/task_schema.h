#pragma once

#include <string>
#include <utility>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"

namespace hybridcat::cli {

/// The features and actions of a built-in task: "sorting" (the paper's example scenario) or
/// "wcst" (the card sorting test).
Result<std::pair<Schema, ActionSet>> taskSchema(const std::string& name);

}  // namespace hybridcat::cli
