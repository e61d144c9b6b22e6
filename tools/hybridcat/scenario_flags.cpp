#include "scenario_flags.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <sstream>

#include "cli_support.h"
#include "hybridcat/eval/sorting/task_family.h"

namespace hybridcat::cli {

Result<eval::sorting::SortingScenarioOptions> ScenarioFlags::resolve(
    eval::sorting::SortingVariant variant) const {
  eval::sorting::SortingScenarioOptions options;
  options.objects = objects;
  options.variant = variant;
  options.family = family;
  std::stringstream in(frequencies);
  std::string field;
  std::size_t i = 0;
  while (std::getline(in, field, ',')) {
    if (i >= eval::sorting::kSortingTypeCount) {
      return Error{ErrorCode::InvalidArgument, "--frequencies: more than six values"};
    }
    try {
      std::size_t used = 0;
      options.frequencies[i] = std::stod(field, &used);
      if (used != field.size()) throw std::invalid_argument(field);
    } catch (const std::exception&) {
      return Error{ErrorCode::InvalidArgument, "--frequencies: '" + field + "' is not a number"};
    }
    ++i;
  }
  if (i != eval::sorting::kSortingTypeCount) {
    return Error{ErrorCode::InvalidArgument,
                 "--frequencies: expected six values (red-apple, green-apple, brown-apple, "
                 "red-block, green-block, yellow-block), got " +
                     std::to_string(i)};
  }
  options.miscolor = miscolor;
  options.second_best = second_best;
  if (auto error = options.validate()) return *error;
  // Loaded for every variant: sweep resolves the scenario once for all its variants.
  auto perceiving = perception.resolve();
  if (!perceiving) return perceiving.error();
  options.perception = std::make_shared<const vision::Perception>(std::move(*perceiving));
  return options;
}

void addScenarioFlags(CLI::App& command, ScenarioFlags& flags) {
  command.add_option("--objects", flags.objects, "objects presented per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
      .add_option("--frequencies", flags.frequencies,
                  "relative frequency of red-apple, green-apple, brown-apple, red-block, "
                  "green-block, yellow-block")
      ->capture_default_str();
  std::string families;
  for (const auto& family : eval::sorting::taskFamilies()) {
    families += (families.empty() ? "" : ", ") + family.name;
  }
  command
      .add_option("--family", flags.family,
                  "task family (" + families + "; docs/results.md, \"Task families\")")
      ->capture_default_str();
  command
      .add_option("--miscolor", flags.miscolor,
                  "share of objects perception sees in a wrong color (their true color's value "
                  "swapped with another's; the supervisor still rewards the true action); not "
                  "for the images variant")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command
      .add_option("--second-best", flags.second_best,
                  "reward in [0, 1) of each object's second-best action, the one after its "
                  "correct action (which stays the best, +1); 0: every other action is -1")
      ->capture_default_str();
  command.add_option("--seed", flags.seed, "seed of the objects, their orders and the learners")
      ->check(within64Bits())
      ->capture_default_str();
  addPerceptionFlags(command, flags.perception, "images variant: ");
}

Result<std::optional<eval::sorting::RuleChange>> RuleChangeFlag::resolve(
    const ObjectStream& multiset) const {
  if (text.empty()) return std::optional<eval::sorting::RuleChange>{};
  auto change = eval::sorting::parseRuleChange(text, multiset);
  if (!change) return Error{change.error().code, "--rule-change: " + change.error().message};
  return std::optional<eval::sorting::RuleChange>{*change};
}

void addRuleChangeFlag(CLI::App& command, RuleChangeFlag& flag) {
  command.add_option("--rule-change", flag.text,
                     "from object STEP on, the named types are rewarded for other actions: "
                     "STEP:TYPE=ACTION,TYPE=ACTION,... (e.g. 75:red-apple=rubbish-bin)");
}

std::string describeMultiset(const ObjectStream& multiset) {
  std::vector<std::pair<std::string, std::size_t>> counts;
  for (const auto& item : multiset.items) {
    auto it = std::find_if(counts.begin(), counts.end(),
                           [&](const auto& entry) { return entry.first == item.type; });
    if (it == counts.end()) {
      counts.emplace_back(item.type, 1);
    } else {
      ++it->second;
    }
  }
  std::string text = std::to_string(multiset.items.size()) + " objects (";
  for (std::size_t i = 0; i < counts.size(); ++i) {
    text += (i ? ", " : "") + std::to_string(counts[i].second) + " " + counts[i].first;
  }
  return text + ")";
}

}  // namespace hybridcat::cli
