#include "hybridcat/eval/sorting/transfer.h"

#include <algorithm>
#include <atomic>

#include "../parallel_for.h"
#include "hybridcat/eval/baselines/linucb.h"
#include "hybridcat/eval/stream_run.h"
#include "hybridcat/knowledge/learner.h"

namespace hybridcat::eval::sorting {
namespace {

const ActionSet& handOverActions() {
  static const ActionSet actions = ActionSet::create({"hand-over", "leave"}).value();
  return actions;
}

struct TaskPosition {
  std::size_t feature = 0;
  std::size_t characteristic = 0;
};

Result<TaskPosition> positionOf(const HandOverTask& task, const Schema& schema) {
  const auto feature = schema.findFeature(task.feature);
  auto known = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
  };
  if (!feature) {
    std::vector<std::string> names;
    for (const Feature& f : schema.features()) names.push_back(f.name);
    return Error{ErrorCode::InvalidArgument, "hand-over task '" + toString(task) +
                                                 "': no feature '" + task.feature +
                                                 "' (known: " + known(names) + ")"};
  }
  const auto& characteristics = schema.feature(*feature).characteristics;
  const auto found = std::find(characteristics.begin(), characteristics.end(), task.characteristic);
  if (found == characteristics.end()) {
    return Error{ErrorCode::InvalidArgument, "hand-over task '" + toString(task) + "': feature '" +
                                                 task.feature + "' has no characteristic '" +
                                                 task.characteristic +
                                                 "' (known: " + known(characteristics) + ")"};
  }
  return TaskPosition{*feature, static_cast<std::size_t>(found - characteristics.begin())};
}

// The share of `runs` that reached the desired categories.
double reachedShare(std::size_t reached, std::size_t runs) {
  return runs == 0 ? 0.0 : static_cast<double>(reached) / static_cast<double>(runs);
}

TransferSummary summariseTransfer(const std::vector<TransferRun>& runs) {
  TransferSummary summary;
  summary.runs = runs.size();
  std::vector<double> first, transferred, scratch, baseline, gain, categories;
  std::size_t transferred_reached = 0, scratch_reached = 0;
  for (const TransferRun& run : runs) {
    first.push_back(static_cast<double>(run.first.wrong_actions));
    transferred.push_back(static_cast<double>(run.transferred.wrong_actions));
    scratch.push_back(static_cast<double>(run.from_scratch.wrong_actions));
    if (run.baseline) baseline.push_back(static_cast<double>(run.baseline->wrong_actions));
    const double difference = scratch.back() - transferred.back();
    gain.push_back(difference);
    summary.transfer_better += difference > 0;
    summary.equal += difference == 0;
    summary.transfer_worse += difference < 0;
    transferred_reached += run.transferred.reached;
    scratch_reached += run.from_scratch.reached;
    categories.push_back(static_cast<double>(run.categories_transferred));
  }
  summary.first_wrong = percentiles(first);
  summary.transferred_wrong = percentiles(transferred);
  summary.scratch_wrong = percentiles(scratch);
  if (!baseline.empty()) summary.baseline_wrong = percentiles(baseline);
  summary.gain = percentiles(gain);
  summary.mean_gain = meanInterval(gain);
  summary.transferred_reached = reachedShare(transferred_reached, runs.size());
  summary.scratch_reached = reachedShare(scratch_reached, runs.size());
  summary.categories_transferred = percentiles(categories);
  return summary;
}

Result<TransferRun> runTransferOrder(const TransferExperimentOptions& options, std::size_t order) {
  const SortExperimentOptions& first = options.first;
  auto family = findTaskFamily(first.scenario.family);
  if (!family) return family.error();
  auto multiset = drawMultiset(first, order, 1);
  if (!multiset) return multiset.error();
  Rng first_order = orderRng(first.seed, order);
  const ObjectStream first_stream = shuffled(*multiset, first_order);
  const std::uint64_t first_seed = learnerSeed(first.seed, order);
  auto learner = knowledge::Learner::create(first_stream.schema, first_stream.actions,
                                            first.learner, first_seed);
  if (!learner) return learner.error();
  auto first_run = runStreamWith(*learner, first_stream);
  if (!first_run) return first_run.error();

  auto second = handOverStream(*multiset, *family, options.second);
  if (!second) return second.error();
  Rng second_order(Rng::derive(first_seed, 1));
  const ObjectStream second_stream = shuffled(*second, second_order);
  const std::uint64_t second_seed = Rng::derive(first_seed, 2);

  auto transferred_state = knowledge::transferredState(learner->state(), second_stream.actions,
                                                       options.transfer, second_seed);
  if (!transferred_state) return transferred_state.error();
  TransferRun run;
  run.first = first_run->measures;
  run.categories_transferred = transferred_state->categories.size();
  auto transferred = knowledge::Learner::fromState(std::move(*transferred_state));
  if (!transferred) return transferred.error();
  auto transferred_run = runStreamWith(*transferred, second_stream);
  if (!transferred_run) return transferred_run.error();
  run.transferred = transferred_run->measures;
  auto scratch_run = runStream(second_stream, first.learner, second_seed);
  if (!scratch_run) return scratch_run.error();
  run.from_scratch = scratch_run->measures;
  if (first.baseline) {
    auto baseline = baselines::runLinUcb(second_stream, *first.baseline, second_seed);
    if (!baseline) return baseline.error();
    run.baseline = *baseline;
  }
  return run;
}

}  // namespace

Result<HandOverTask> parseHandOverTask(std::string_view text, const TaskFamily& family) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0 || equals + 1 == text.size()) {
    return Error{ErrorCode::InvalidArgument, "hand-over task '" + std::string(text) +
                                                 "': expected FEATURE=CHARACTERISTIC, e.g. "
                                                 "color=red"};
  }
  HandOverTask task{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
  auto position = positionOf(task, family.schema);
  if (!position) return position.error();
  return task;
}

std::string toString(const HandOverTask& task) { return task.feature + "=" + task.characteristic; }

std::vector<HandOverTask> handOverTasks(const TaskFamily& family) {
  std::vector<HandOverTask> tasks;
  for (std::size_t f = 0; f < family.schema.featureCount(); ++f) {
    const Feature& feature = family.schema.feature(f);
    for (std::size_t c = 0; c < feature.characteristics.size(); ++c) {
      const auto showing =
          std::count_if(family.types.begin(), family.types.end(),
                        [&](const TaskType& t) { return t.characteristics[f] == c; });
      if (showing > 0 && static_cast<std::size_t>(showing) < family.types.size()) {
        tasks.push_back({feature.name, feature.characteristics[c]});
      }
    }
  }
  return tasks;
}

Result<ObjectStream> handOverStream(const ObjectStream& stream,
                                    const TaskFamily& family,
                                    const HandOverTask& task) {
  auto position = positionOf(task, family.schema);
  if (!position) return position.error();
  if (stream.schema != family.schema) {
    return Error{
        ErrorCode::InvalidArgument,
        "hand-over task: the stream's features are not those of family '" + family.name + "'"};
  }
  ObjectStream out{stream.schema, handOverActions(), {}};
  out.items.reserve(stream.items.size());
  for (const StreamItem& item : stream.items) {
    const auto type = std::find_if(family.types.begin(), family.types.end(),
                                   [&](const TaskType& t) { return t.name == item.type; });
    if (type == family.types.end()) {
      return Error{ErrorCode::InvalidInput, "hand-over task: object type '" + item.type +
                                                "' is not one of family '" + family.name + "'"};
    }
    StreamItem retasked = item;
    retasked.rewards.clear();
    retasked.correct_action =
        type->characteristics[position->feature] == position->characteristic ? 0 : 1;
    out.items.push_back(std::move(retasked));
  }
  return out;
}

Result<TransferExperimentResult> runTransferExperiment(const TransferExperimentOptions& options,
                                                       const ProgressCallback& progress) {
  const SortExperimentOptions& first = options.first;
  if (first.permutations == 0) {
    return Error{ErrorCode::InvalidArgument, "permutations must be at least 1"};
  }
  if (auto error = first.learner.validate()) return *error;
  if (auto error = first.scenario.validate()) return *error;
  if (first.scenario.variant == SortingVariant::Images) {
    return Error{ErrorCode::InvalidArgument,
                 "transfer: the images variant is not supported (the second task's rewards "
                 "follow each object's true type, which misperceived pictures do not show)"};
  }
  if (first.scenario.miscolor > 0.0) {
    return Error{ErrorCode::InvalidArgument,
                 "transfer: miscolored objects are not supported (the second task rewards by "
                 "each object's true type)"};
  }
  auto family = findTaskFamily(first.scenario.family);
  if (!family) return family.error();
  if (auto position = positionOf(options.second, family->schema); !position) {
    return position.error();
  }
  std::vector<std::optional<Result<TransferRun>>> results(first.permutations);
  std::atomic<std::size_t> done{0};
  detail::parallelFor(first.permutations, first.threads, [&](std::size_t i) {
    results[i] = runTransferOrder(options, i);
    if (progress) progress(++done, first.permutations);
  });
  TransferExperimentResult result;
  for (auto& run : results) {
    if (!run->ok()) return run->error();
    result.runs.push_back(**run);
  }
  result.summary = summariseTransfer(result.runs);
  return result;
}

}  // namespace hybridcat::eval::sorting
