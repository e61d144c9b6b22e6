#pragma once

#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::cli {

/// The features and actions of a built-in task: "sorting" (the paper's example scenario) or
/// "wcst" (the card sorting test).
Result<std::pair<knowledge::Schema, knowledge::ActionSet>> taskSchema(const std::string& name);

/// Opens the store at `path`, printing nothing; the error says why it was refused.
Result<io::KnowledgeStore> openStore(const std::string& path);

}  // namespace hybridcat::cli
