#include "hybridcat/eval/wcst/card_test_json.h"

#include "hybridcat/eval/records_json.h"
#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::eval::wcst {
nlohmann::json testToJson(const TestRecord& test) {
  const Score& s = test.score;
  return {{"seed", test.seed},
          {"cards", s.cards},
          {"completed", s.completed},
          {"categories_completed", s.categories_completed},
          {"errors", s.errors},
          {"perseverative_responses", s.perseverative_responses},
          {"perseverative_errors", s.perseverative_errors},
          {"nonperseverative_errors", s.nonperseverative_errors},
          {"simple_perseverative_errors", s.simple_perseverative_errors},
          {"trials_to_first_category", s.trials_to_first_category
                                           ? nlohmann::json(*s.trials_to_first_category)
                                           : nlohmann::json(nullptr)},
          {"failures_to_maintain_set", s.failures_to_maintain_set},
          {"final_categories", test.final_categories}};
}

nlohmann::json summaryToJson(const WcstSummary& summary, bool learner) {
  nlohmann::json s = nlohmann::json::object();
  s["tests"] = summary.tests;
  for (const SummaryMeasure& m : summaryMeasures()) {
    s[m.name] = percentilesToJson(summary.*(m.field));
  }
  s["completed_fraction"] = summary.completed_fraction;
  if (learner) s["rule_weight_highest_fraction"] = summary.rule_weight_highest_fraction;
  return s;
}

void writeTestsCsv(const std::vector<TestRecord>& tests, std::ostream& out) {
  if (tests.empty()) return;
  const nlohmann::json header = testToJson(tests.front());
  out << "seed";
  for (const auto& item : header.items()) {
    if (item.key() != "seed") out << ',' << item.key();
  }
  out << '\n';
  for (const TestRecord& test : tests) {
    const nlohmann::json row = testToJson(test);
    out << test.seed;
    for (const auto& item : row.items()) {
      if (item.key() == "seed") continue;
      const auto& value = item.value();
      out << ',';
      if (value.is_boolean()) {
        out << (value.get<bool>() ? 1 : 0);
      } else if (!value.is_null()) {
        out << value.dump();
      }
    }
    out << '\n';
  }
}

nlohmann::json cardTestDocument(const TestOptions& setup,
                                std::string_view protocol_name,
                                const std::vector<TestRecord>& tests,
                                bool per_test) {
  const bool learner = setup.agent == AgentKind::Learner;
  nlohmann::json out;
  out["protocol"] = protocol_name;
  out["agent"] = toString(setup.agent);
  out["card_cap"] = setup.protocol.card_cap;
  if (learner) {
    out["learner"] = io::optionsToJson(setup.learner);
    out["key_cards"] = toString(setup.key_cards);
  }
  out["summary"] = summaryToJson(summarise(tests), learner);
  if (per_test) {
    nlohmann::json list = nlohmann::json::array();
    for (const TestRecord& test : tests) list.push_back(testToJson(test));
    out["tests"] = std::move(list);
  }
  return out;
}

}  // namespace hybridcat::eval::wcst
