// hybridcat.wcst: the Wisconsin Card Sorting Test as `hybridcat wcst` runs it.

#include <pybind11/stl.h>

#include "bindings.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/eval/wcst/agents.h"
#include "hybridcat/eval/wcst/card_test.h"
#include "hybridcat/eval/wcst/card_test_json.h"
#include "hybridcat/eval/wcst/protocol.h"
#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::python {
namespace {

namespace wcst = eval::wcst;

// As `hybridcat wcst --json` prints it, without the provenance; the tests only when asked.
py::dict run(std::size_t tests,
             std::uint64_t first_seed,
             const std::string& protocol,
             const std::string& agent,
             const py::object& options,
             const std::string& key_cards,
             std::size_t cap,
             std::size_t threads,
             bool per_test) {
  wcst::TestOptions setup;
  setup.protocol = valueOr(wcst::Protocol::byName(protocol));
  if (cap > 0) setup.protocol.card_cap = cap;
  setup.agent = valueOr(fromString<wcst::AgentKind>(agent));
  setup.key_cards = valueOr(fromString<wcst::KeyCards>(key_cards));
  setup.learner = optionsFrom(options);
  setup.keep_trials = false;
  if (tests == 0) raise({ErrorCode::InvalidArgument, "tests: at least one test"});
  Result<std::vector<wcst::TestRecord>> records = Error{};
  {
    py::gil_scoped_release release;
    records = wcst::runTests(setup, first_seed, tests, threads);
  }
  const auto done = valueOr(std::move(records));
  const nlohmann::json out = wcst::cardTestDocument(setup, protocol, done, per_test);
  return toPython(out);
}

}  // namespace

void bindWcst(py::module_& module) {
  module.def("run", &run, py::arg("tests") = 1000, py::kw_only(), py::arg("first_seed") = 1,
             py::arg("protocol") = "paper", py::arg("agent") = "learner",
             py::arg("options") = "relearning", py::arg("key_cards") = "shown", py::arg("cap") = 0,
             py::arg("threads") = 0, py::arg("per_test") = false,
             "Administers `tests` card tests (seeds first_seed, first_seed + 1, ...) as "
             "`hybridcat wcst` does and returns what `wcst --json` prints: the summary, and with "
             "per_test every test's score. protocol: paper or standard; agent: learner, ideal "
             "or random; key_cards: shown or hidden; cap: cards at most (0: the protocol's).");
}

}  // namespace hybridcat::python
