// hybridcat params: the learner's tunable options, their ranges and the presets' values.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/knowledge/learner_options.h"
#include "text_table.h"

namespace hybridcat::cli {

void addParamsCommand(CLI::App& app, Runner& runner) {
  auto json = std::make_shared<bool>(false);
  auto* command = app.add_subcommand(
      "params", "List the learner's options with their ranges and the presets' values");
  command->add_flag("--json", *json, "print JSON instead of a table");
  command->callback([json, &runner] {
    runner = [json] {
      using namespace knowledge;
      const auto names = LearnerOptions::presetNames();
      std::vector<LearnerOptions> presets;
      for (const auto& name : names) presets.push_back(LearnerOptions::preset(name).value());
      if (*json) {
        const nlohmann::json out = io::parametersToJson();
        std::cout << out.dump(2) << '\n';
        return kExitOk;
      }
      std::vector<std::string> header{"group", "name"};
      header.insert(header.end(), names.begin(), names.end());
      header.insert(header.end(), {"range", "meaning"});
      TextTable table(header);
      // By group, so that what acts together is read together.
      std::vector<knowledge::ParameterInfo> parameters = learnerParameters();
      std::stable_sort(parameters.begin(), parameters.end(),
                       [](const auto& a, const auto& b) { return a.group < b.group; });
      // A bound too small for two decimals (decay_risk's 1e-12) keeps its own digits.
      auto bound = [](double value) {
        if (value == 0.0 || std::abs(value) >= 0.01) return formatNumber(value, 2);
        std::ostringstream out;
        out << value;
        return out.str();
      };
      for (const auto& p : parameters) {
        std::string range;
        if (p.numeric) {
          range = "[" + bound(p.min) + ", " + bound(p.max) + "]";
        } else {
          for (const auto& c : p.choices) range += (range.empty() ? "" : "|") + c;
        }
        std::vector<std::string> row{p.group, p.name};
        for (const auto& preset : presets) row.push_back(getParameter(preset, p.name).value());
        std::string meaning = p.description;
        if (!p.acts_only_with.empty()) meaning += " (acts only with " + p.acts_only_with + ")";
        row.insert(row.end(), {range, meaning});
        table.addRow(row);
      }
      table.print(std::cout);
      return kExitOk;
    };
  });
}

}  // namespace hybridcat::cli
