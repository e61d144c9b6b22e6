#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "hybridcat/eval/wcst/card_test.h"

namespace hybridcat::eval::wcst {

/// One test's scores, as `hybridcat wcst --json` lists them (and --csv's columns).
nlohmann::json testToJson(const TestRecord& test);

/// The percentiles of every score over the tests; `learner` adds how often the rule's weight
/// was the highest, which only the learner has.
nlohmann::json summaryToJson(const WcstSummary& summary, bool learner);

/// What `hybridcat wcst --json` prints and hybridcat.wcst.run() returns: the protocol (by the
/// name it was chosen by), the agent, the card cap, the learner's options and key cards (for the
/// learner), the summary of `tests`, and each test's scores when `per_test`. The tool adds its
/// provenance.
nlohmann::json cardTestDocument(const TestOptions& setup,
                                std::string_view protocol_name,
                                const std::vector<TestRecord>& tests,
                                bool per_test);

/// `hybridcat wcst --csv`: a header, then one line per test with testToJson()'s scores (seed
/// first, true as 1, an unknown score empty). Writes nothing for no tests.
void writeTestsCsv(const std::vector<TestRecord>& tests, std::ostream& out);

}  // namespace hybridcat::eval::wcst
