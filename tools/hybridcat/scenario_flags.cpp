#include "scenario_flags.h"

#include <CLI/CLI.hpp>
#include <memory>
#include <sstream>

namespace hybridcat::cli {

Result<eval::SortingScenarioOptions> ScenarioFlags::resolve(eval::SortingVariant variant) const {
  eval::SortingScenarioOptions options;
  options.objects = objects;
  options.variant = variant;
  std::stringstream in(frequencies);
  std::string field;
  std::size_t i = 0;
  while (std::getline(in, field, ',')) {
    if (i >= eval::kSortingTypeCount) {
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
  if (i != eval::kSortingTypeCount) {
    return Error{ErrorCode::InvalidArgument,
                 "--frequencies: expected six values (red-apple, green-apple, brown-apple, "
                 "red-block, green-block, yellow-block), got " +
                     std::to_string(i)};
  }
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
  command.add_option("--seed", flags.seed, "seed of the objects, their orders and the learners")
      ->capture_default_str();
  addPerceptionFlags(command, flags.perception, "images variant: ");
}

}  // namespace hybridcat::cli
