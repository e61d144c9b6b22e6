#pragma once

#include <string_view>
#include <utility>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"

namespace hybridcat::eval {

/// The features and actions of a built-in task: "sorting" (the paper's example scenario) or
/// "wcst" (the card sorting test's cards and piles). An unknown name is an InvalidArgument that
/// lists the known ones.
Result<std::pair<Schema, ActionSet>> builtinTask(std::string_view name);

}  // namespace hybridcat::eval
