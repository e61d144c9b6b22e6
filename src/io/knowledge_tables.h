#pragma once

#include <sqlite3.h>

#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::io::detail {

/// The knowledge as tables that plain SQL can query (docs/file_formats.md): the tasks a file
/// holds, and per task the learner's counters, its options, its weights, and per category its
/// interval vectors, their intervals and its experiences.
extern const char* const kKnowledgeTablesSql;

/// A knowledge table of a store before version 9 and its columns but the task's.
struct TableColumns {
  const char* table;
  const char* columns;
};
/// The knowledge tables of a store before version 9, which held one task: what migration
/// copies into kKnowledgeTablesSql's tables.
const std::vector<TableColumns>& knowledgeTablesBeforeTasks();

/// Writes everything of task `task`'s `state` but its categories: the learner row and the
/// weights (every step), and the options when `with_options`.
Status writeLearnerRow(sqlite3* db,
                       const std::string& task,
                       const knowledge::LearnerState& state,
                       bool with_options,
                       const std::string& what);

/// Makes the category tables hold `now` where they hold `stored` (both sorted by id), writing
/// only the categories that differ, and updates `stored` to match. Inside the caller's
/// transaction.
Status syncCategories(sqlite3* db,
                      const std::string& task,
                      const knowledge::LearnerState& header,
                      std::vector<knowledge::Category>& stored,
                      std::span<const knowledge::Category* const> now,
                      const std::string& what);

/// As syncCategories(), for the categories with the given ids only (sorted, unique): those a
/// learning step may have changed.
Status syncTouchedCategories(sqlite3* db,
                             const std::string& task,
                             const knowledge::LearnerState& header,
                             std::vector<knowledge::Category>& stored,
                             std::span<const knowledge::CategoryId> touched,
                             const knowledge::Learner& learner,
                             const std::string& what);

/// Reads the state the tables hold for task `task`; `header` gives the schema and actions. A
/// table that does not hold a whole state is an InvalidInput naming what is wrong. A version 2
/// store, read as it is, has no world_changes column, one of version 4 or before no
/// volatility_evidence, one before version 9 no task column, one before version 10 no
/// last_surprised (`store_version` says which).
Result<knowledge::LearnerState> readKnowledgeTables(sqlite3* db,
                                                    const std::string& task,
                                                    const knowledge::LearnerState& header,
                                                    const std::string& what,
                                                    int store_version);

}  // namespace hybridcat::io::detail
