// hybridcat params: the learner's tunable options, their ranges and the presets' values.

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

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
      std::vector<std::string> header{"name"};
      header.insert(header.end(), names.begin(), names.end());
      header.insert(header.end(), {"range", "meaning"});
      TextTable table(header);
      for (const auto& p : learnerParameters()) {
        std::string range;
        if (p.numeric) {
          range = "[" + formatNumber(p.min, 2) + ", " + formatNumber(p.max, 2) + "]";
        } else {
          for (const auto& c : p.choices) range += (range.empty() ? "" : "|") + c;
        }
        std::vector<std::string> row{p.name};
        for (const auto& preset : presets) row.push_back(getParameter(preset, p.name).value());
        row.insert(row.end(), {range, p.description});
        table.addRow(row);
      }
      table.print(std::cout);
      return kExitOk;
    };
  });
}

}  // namespace hybridcat::cli
