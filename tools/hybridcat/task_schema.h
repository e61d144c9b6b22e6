#pragma once

#include <string>
#include <utility>

#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/action_set.h"
#include "hybridcat/knowledge/schema.h"

namespace hybridcat::cli {

/// The features and actions of a built-in task: "sorting" (the paper's example scenario) or
/// "wcst" (the card sorting test).
Result<std::pair<knowledge::Schema, knowledge::ActionSet>> taskSchema(const std::string& name);

}  // namespace hybridcat::cli
