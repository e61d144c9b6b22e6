// hybridcat.sorting: the sorting scenario as `hybridcat sort` and `stream` run it, giving the
// summaries and runs that `sort --json` prints, and the streams themselves for other learners.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/eval/records_json.h"
#include "hybridcat/eval/reward_noise.h"
#include "hybridcat/eval/sorting/experiment.h"
#include "hybridcat/eval/sorting/rule_change.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/sorting/summary_json.h"
#include "hybridcat/eval/sorting/task_family.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/stream_csv.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::python {
namespace {

namespace sorting = eval::sorting;

sorting::SortingScenarioOptions scenario(const std::string& variant,
                                         std::size_t objects,
                                         const std::string& family,
                                         const py::object& frequencies,
                                         double miscolor,
                                         double second_best,
                                         const py::object& perception) {
  sorting::SortingScenarioOptions options;
  options.variant = valueOr(fromString<sorting::SortingVariant>(variant));
  options.objects = objects;
  options.family = family;
  options.miscolor = miscolor;
  options.second_best = second_best;
  if (!frequencies.is_none()) {
    const auto given = frequencies.cast<std::vector<double>>();
    if (given.size() != sorting::kSortingTypeCount) {
      raise({ErrorCode::InvalidArgument,
             "frequencies: expected six values (red-apple, green-apple, brown-apple, red-block, "
             "green-block, yellow-block), got " +
                 std::to_string(given.size())});
    }
    std::copy(given.begin(), given.end(), options.frequencies.begin());
  }
  if (auto error = options.validate()) raise(*error);
  if (!perception.is_none()) {
    options.perception = perception.cast<std::shared_ptr<vision::Perception>>();
  } else if (options.variant == sorting::SortingVariant::Images) {
    options.perception = std::make_shared<const vision::Perception>(
        valueOr(vision::Perception::withShippedModels()));
  }
  return options;
}

std::optional<sorting::RuleChange> ruleChange(const py::object& text, const ObjectStream& stream) {
  if (text.is_none()) return std::nullopt;
  auto change = sorting::parseRuleChange(text.cast<std::string>(), stream);
  if (!change) raise({change.error().code, "rule_change: " + change.error().message});
  return *change;
}

sorting::SortExperimentOptions experiment(const py::object& options,
                                          std::uint64_t seed,
                                          std::size_t permutations,
                                          double baseline_alpha,
                                          double flip_rewards,
                                          std::size_t threads) {
  if (auto error = eval::checkFlipRate(flip_rewards, "flip_rewards")) raise(*error);
  sorting::SortExperimentOptions experiment;
  experiment.learner = optionsFrom(options);
  experiment.seed = seed;
  experiment.permutations = permutations;
  experiment.threads = threads;
  experiment.baseline = eval::baselines::LinUcbOptions{baseline_alpha};
  experiment.reward_flip_rate = flip_rewards;
  return experiment;
}

// As `hybridcat sort --json` prints it, without the provenance and the input's description.
py::dict report(const sorting::SortExperimentResult& result,
                const ObjectStream& multiset,
                const sorting::SortExperimentOptions& experiment,
                bool steps) {
  return toPython(sorting::sortDocument(result, multiset, experiment, steps));
}

py::dict run(const std::string& variant,
             std::size_t objects,
             std::size_t permutations,
             std::uint64_t seed,
             const std::string& family,
             const py::object& frequencies,
             double miscolor,
             double second_best,
             const py::object& options,
             bool redraw,
             const py::object& rule_change,
             double flip_rewards,
             double baseline_alpha,
             std::size_t threads,
             bool steps,
             const py::object& perception) {
  auto setup = experiment(options, seed, permutations, baseline_alpha, flip_rewards, threads);
  setup.scenario =
      scenario(variant, objects, family, frequencies, miscolor, second_best, perception);
  setup.redraw_objects = redraw;
  setup.keep_steps = steps;
  // Order 0's multiset names the rule change's types and is reported; redrawn orders draw
  // theirs as they run.
  Result<ObjectStream> first = Error{};
  {
    py::gil_scoped_release release;
    first = sorting::drawMultiset(setup, 0, threads);
  }
  const ObjectStream multiset = valueOr(std::move(first));
  setup.rule_change = ruleChange(rule_change, multiset);
  Result<sorting::SortExperimentResult> result = Error{};
  {
    py::gil_scoped_release release;
    if (redraw) {
      result = sorting::runPermutations(
          [&](std::size_t order) -> Result<ObjectStream> {
            if (order == 0) return multiset;
            return sorting::drawMultiset(setup, order, 1);
          },
          setup);
    } else {
      result = sorting::runPermutations(multiset, setup);
    }
  }
  return report(valueOr(std::move(result)), multiset, setup, steps);
}

py::dict runStream(const py::handle& path,
                   const py::object& options,
                   std::uint64_t seed,
                   const py::object& permutations,
                   const py::object& rule_change,
                   double flip_rewards,
                   double baseline_alpha,
                   std::size_t threads,
                   bool steps) {
  const std::string file = py::str(py::module_::import("os").attr("fspath")(path));
  const ObjectStream stream = valueOr(io::readStreamCsvFile(file));
  if (stream.items.empty())
    raise({ErrorCode::InvalidInput, file + ": the stream holds no objects"});
  auto setup =
      experiment(options, seed, permutations.is_none() ? 1 : permutations.cast<std::size_t>(),
                 baseline_alpha, flip_rewards, threads);
  setup.keep_steps = steps;
  setup.rule_change = ruleChange(rule_change, stream);
  Result<sorting::SortExperimentResult> result = Error{};
  {
    py::gil_scoped_release release;
    if (permutations.is_none()) {
      // One run in the file's order, as `hybridcat sort --stream` without --permutations.
      const ObjectStream presented =
          setup.rule_change ? sorting::withRuleChange(stream, *setup.rule_change) : stream;
      auto single = sorting::runOrder(presented, setup, sorting::learnerSeed(seed, 0));
      if (single) {
        sorting::SortExperimentResult one;
        one.runs.push_back(std::move(*single));
        one.summary = sorting::summarise(one.runs);
        result = std::move(one);
      } else {
        result = single.error();
      }
    } else {
      result = sorting::runPermutations(stream, setup);
    }
  }
  return report(valueOr(std::move(result)), stream, setup, steps);
}

// The stream `hybridcat stream --permutation ORDER` writes, as arrays.
py::dict makeStream(const std::string& variant,
                    std::size_t objects,
                    std::uint64_t seed,
                    const std::string& family,
                    const py::object& frequencies,
                    double miscolor,
                    double second_best,
                    std::size_t order,
                    bool redraw,
                    const py::object& rule_change,
                    const py::object& perception) {
  const auto options =
      scenario(variant, objects, family, frequencies, miscolor, second_best, perception);
  if (redraw && order == 0) {
    raise({ErrorCode::InvalidArgument,
           "redraw: objects are drawn per order, so name one with order"});
  }
  Result<ObjectStream> multiset = Error{};
  {
    py::gil_scoped_release release;
    Rng multiset_rng =
        redraw ? sorting::redrawnMultisetRng(seed, order - 1) : sorting::multisetRng(seed);
    multiset = sorting::makeSortingMultiset(options, multiset_rng);
  }
  ObjectStream stream = valueOr(std::move(multiset));
  if (order > 0) {
    Rng order_rng = sorting::orderRng(seed, order - 1);
    stream = sorting::shuffled(stream, order_rng);
  }
  if (auto change = ruleChange(rule_change, stream)) {
    stream = sorting::withRuleChange(std::move(stream), *change);
  }
  const auto rows = static_cast<py::ssize_t>(stream.items.size());
  const auto width = static_cast<py::ssize_t>(stream.schema.valueCount());
  const auto actions = static_cast<py::ssize_t>(stream.actions.size());
  py::array_t<double> values({rows, width});
  py::array_t<double> rewards({rows, actions});
  py::list types, correct;
  for (py::ssize_t i = 0; i < rows; ++i) {
    const StreamItem& item = stream.items[static_cast<std::size_t>(i)];
    std::copy(item.values.begin(), item.values.end(), values.mutable_data(i, 0));
    for (py::ssize_t a = 0; a < actions; ++a) {
      *rewards.mutable_data(i, a) = rewardOf(item, static_cast<ActionId>(a));
    }
    types.append(item.type);
    correct.append(stream.actions.name(item.correct_action));
  }
  py::dict out;
  out["schema"] = schemaToPython(stream.schema);
  out["actions"] = stream.actions.names();
  out["values"] = values;
  out["types"] = types;
  out["correct_actions"] = correct;
  out["rewards"] = rewards;
  return out;
}

}  // namespace

void bindSorting(py::module_& module) {
  module.def(
      "run", &run, py::arg("variant") = "exact", py::kw_only(), py::arg("objects") = 100,
      py::arg("permutations") = 50, py::arg("seed") = 1, py::arg("family") = "sorting",
      py::arg("frequencies") = py::none(), py::arg("miscolor") = 0.0, py::arg("second_best") = 0.0,
      py::arg("options") = "default", py::arg("redraw") = false,
      py::arg("rule_change") = py::none(), py::arg("flip_rewards") = 0.0,
      py::arg("baseline_alpha") = 0.25, py::arg("threads") = 0, py::arg("steps") = false,
      py::arg("perception") = py::none(),
      "Runs the sorting scenario as `hybridcat sort` does and returns what `sort --json` "
      "prints: the options, the summary (beside the LinUCB baseline on the same orders) "
      "and every run. variant: exact, uncertain, continuous or images; flip_rewards: the "
      "share of rewards given the wrong way round (`sort --flip-rewards`); miscolor: the "
      "share of objects seen in a wrong color (`sort --miscolor`); second_best: the reward of "
      "each object's second-best action (`sort --second-best`).");
  module.def("run_stream", &runStream, py::arg("path"), py::kw_only(),
             py::arg("options") = "default", py::arg("seed") = 1,
             py::arg("permutations") = py::none(), py::arg("rule_change") = py::none(),
             py::arg("flip_rewards") = 0.0, py::arg("baseline_alpha") = 0.25,
             py::arg("threads") = 0, py::arg("steps") = false,
             "Runs a stream CSV file as `hybridcat sort --stream` does: once in the file's order, "
             "or in `permutations` random orders.");
  module.def("make_stream", &makeStream, py::arg("variant") = "exact", py::kw_only(),
             py::arg("objects") = 100, py::arg("seed") = 1, py::arg("family") = "sorting",
             py::arg("frequencies") = py::none(), py::arg("miscolor") = 0.0,
             py::arg("second_best") = 0.0, py::arg("order") = 1, py::arg("redraw") = false,
             py::arg("rule_change") = py::none(), py::arg("perception") = py::none(),
             "The objects of order `order` of an experiment (0: the multiset unshuffled), as "
             "`hybridcat stream --permutation ORDER` writes them: values (objects x values), "
             "types, correct_actions, rewards (objects x actions: what each action is given), "
             "schema and actions.");
  module.def("learner_seed", &sorting::learnerSeed, py::arg("seed"), py::arg("run"),
             "The seed of run `run`'s learner (0-based) in an experiment with seed `seed`.");
  module.def(
      "variants",
      [] {
        std::vector<std::string> names;
        for (const auto& entry : enumNames(sorting::SortingVariant{}).entries) {
          names.emplace_back(entry.second);
        }
        return names;
      },
      "The variants run() knows.");
  module.def(
      "families",
      [] {
        py::dict dict;
        for (const auto& family : sorting::taskFamilies()) {
          dict[py::str(family.name)] = family.description;
        }
        return dict;
      },
      "The task families and what each is.");
}

}  // namespace hybridcat::python
