#include "hybridcat/eval/sorting/task_family.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::eval::sorting {
namespace {

// Color (red 0, green 1, yellow 2, brown 3) and shape (circular 0, rectangular 1) as in
// Schema::sortingScenario().
enum : std::size_t { kRed, kGreen, kYellow, kBrown };
enum : std::size_t { kRound, kSquare };
enum : std::size_t { kSmall, kMedium, kLarge };

const std::vector<Feature>& colorAndShape() {
  static const std::vector<Feature> features = Schema::sortingScenario().features();
  return features;
}

Schema schemaOf(std::vector<Feature> features) {
  return Schema::create(std::move(features)).value();
}
ActionSet actionsOf(std::vector<std::string> names) {
  return ActionSet::create(std::move(names)).value();
}

TaskFamily paperSorting() {
  TaskFamily family{"sorting",
                    "the paper's scenario: red and green apples to the fruit basket, brown "
                    "apples to the rubbish bin, blocks to the toy box",
                    Schema::sortingScenario(),
                    ActionSet::sortingScenario(),
                    {}};
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    const auto type = static_cast<SortingType>(i);
    const auto values = exactFeatures(type);
    const auto color = static_cast<std::size_t>(std::find(values.begin(), values.begin() + 4, 1.0) -
                                                values.begin());
    const std::size_t shape = values[4] == 1.0 ? kRound : kSquare;
    family.types.push_back({std::string(toString(type)), {color, shape}, correctAction(type)});
  }
  return family;
}

TaskFamily sizes() {
  // A third feature that only some types need: large blocks go to the shelf, small and medium
  // ones to the toy box, while an apple's size never matters.
  auto features = colorAndShape();
  features.push_back({"size", {"small", "medium", "large"}});
  TaskFamily family{"sizes",
                    "a size feature (small, medium, large) that matters for blocks only: large "
                    "blocks to a shelf",
                    schemaOf(features),
                    actionsOf({"toy-box", "fruit-basket", "rubbish-bin", "shelf"}),
                    {}};
  family.types = {
      {"small-red-apple", {kRed, kRound, kSmall}, 1},
      {"large-red-apple", {kRed, kRound, kLarge}, 1},
      {"medium-green-apple", {kGreen, kRound, kMedium}, 1},
      {"small-brown-apple", {kBrown, kRound, kSmall}, 2},
      {"large-brown-apple", {kBrown, kRound, kLarge}, 2},
      {"small-red-block", {kRed, kSquare, kSmall}, 0},
      {"medium-yellow-block", {kYellow, kSquare, kMedium}, 0},
      {"large-green-block", {kGreen, kSquare, kLarge}, 3},
      {"large-yellow-block", {kYellow, kSquare, kLarge}, 3},
  };
  return family;
}

TaskFamily fiveActions() {
  TaskFamily family{
      "five-actions",
      "five actions: apples as in the paper, blocks into a box of their color",
      Schema::sortingScenario(),
      actionsOf({"fruit-basket", "rubbish-bin", "red-box", "green-box", "yellow-box"}),
      {}};
  family.types = {
      {"red-apple", {kRed, kRound}, 0},      {"green-apple", {kGreen, kRound}, 0},
      {"brown-apple", {kBrown, kRound}, 1},  {"red-block", {kRed, kSquare}, 2},
      {"green-block", {kGreen, kSquare}, 3}, {"yellow-block", {kYellow, kSquare}, 4},
  };
  return family;
}

TaskFamily conjunction() {
  // Neither color nor shape alone decides: red and round goes where green and square goes,
  // red and square where green and round. No weighted sum of the two features separates them.
  TaskFamily family{"conjunction",
                    "the action depends on color and shape together: red apples and green "
                    "blocks to the fruit basket, green apples and red blocks to the toy box",
                    Schema::sortingScenario(),
                    ActionSet::sortingScenario(),
                    {}};
  family.types = {
      {"red-apple", {kRed, kRound}, 1},     {"green-block", {kGreen, kSquare}, 1},
      {"green-apple", {kGreen, kRound}, 0}, {"red-block", {kRed, kSquare}, 0},
      {"brown-apple", {kBrown, kRound}, 2}, {"yellow-block", {kYellow, kSquare}, 0},
  };
  return family;
}

TaskFamily lateType() {
  TaskFamily family = paperSorting();
  family.name = "late-type";
  family.description =
      "the paper's scenario, and from the 60th object on also yellow apples (to the fruit "
      "basket), a type nothing before resembled in color";
  family.types.push_back({"yellow-apple", {kYellow, kRound}, 1, 1.0, 59});
  return family;
}

}  // namespace

void drawFeatureValues(
    std::size_t truth, std::size_t width, FeatureNoise noise, Rng& rng, double* out) {
  std::fill(out, out + width, 0.0);
  if (noise == FeatureNoise::Exact || width == 1) {
    out[truth] = 1.0;
    return;
  }
  if (noise == FeatureNoise::Grid) {
    constexpr int kQuanta = 20;                                          // 1 / 0.05
    const int true_quanta = 12 + static_cast<int>(rng.uniformIndex(8));  // 0.60 .. 0.95
    std::vector<int> quanta(width, 0);
    quanta[truth] = true_quanta;
    for (int q = true_quanta; q < kQuanta; ++q) {
      std::size_t other = rng.uniformIndex(width - 1);
      if (other >= truth) ++other;
      ++quanta[other];
    }
    for (std::size_t i = 0; i < width; ++i) out[i] = quanta[i] / static_cast<double>(kQuanta);
    return;
  }
  // Continuous: the remainder is split by normalised exponential draws, i.e. uniformly over
  // the simplex of the other characteristics.
  const double v = 0.55 + 0.45 * rng.uniform01();
  out[truth] = v;
  double sum = 0.0;
  for (std::size_t i = 0; i < width; ++i) {
    if (i == truth) continue;
    out[i] = -std::log(1.0 - rng.uniform01());
    sum += out[i];
  }
  for (std::size_t i = 0; i < width; ++i) {
    if (i != truth)
      out[i] = sum > 0.0 ? (1.0 - v) * out[i] / sum : (1.0 - v) / static_cast<double>(width - 1);
  }
}

const std::vector<TaskFamily>& taskFamilies() {
  static const std::vector<TaskFamily> families{paperSorting(), sizes(), fiveActions(),
                                                conjunction(), lateType()};
  return families;
}

Result<TaskFamily> findTaskFamily(std::string_view name) {
  std::string known;
  for (const TaskFamily& family : taskFamilies()) {
    if (family.name == name) return family;
    known += (known.empty() ? "" : ", ") + family.name;
  }
  return Error{ErrorCode::InvalidArgument,
               "unknown task family '" + std::string(name) + "' (known: " + known + ")"};
}

std::vector<std::size_t> largestRemainderCounts(const std::vector<double>& frequencies,
                                                std::size_t objects) {
  const double sum = std::accumulate(frequencies.begin(), frequencies.end(), 0.0);
  std::vector<std::size_t> counts(frequencies.size(), 0);
  std::vector<double> remainder(frequencies.size(), 0.0);
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const double exact = static_cast<double>(objects) * frequencies[i] / sum;
    counts[i] = static_cast<std::size_t>(std::floor(exact));
    remainder[i] = exact - std::floor(exact);
    assigned += counts[i];
  }
  std::vector<std::size_t> order(frequencies.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t k = 0; assigned < objects; ++k, ++assigned) ++counts[order[k % order.size()]];
  return counts;
}

Result<ObjectStream> makeFamilyMultiset(const TaskFamily& family,
                                        std::size_t objects,
                                        FeatureNoise noise,
                                        Rng& rng) {
  if (objects == 0) return Error{ErrorCode::InvalidArgument, "objects must be at least 1"};
  std::vector<double> frequencies;
  for (const TaskType& type : family.types) frequencies.push_back(type.frequency);
  const auto counts = largestRemainderCounts(frequencies, objects);
  ObjectStream stream{family.schema, family.actions, {}};
  const Schema& schema = family.schema;
  for (std::size_t t = 0; t < family.types.size(); ++t) {
    const TaskType& type = family.types[t];
    for (std::size_t n = 0; n < counts[t]; ++n) {
      StreamItem item;
      item.type = type.name;
      item.correct_action = type.action;
      item.first_position = type.first_position;
      item.values.assign(schema.valueCount(), 0.0);
      for (std::size_t f = 0; f < schema.featureCount(); ++f) {
        drawFeatureValues(type.characteristics[f], schema.width(f), noise, rng,
                          item.values.data() + schema.offset(f));
      }
      stream.items.push_back(std::move(item));
    }
  }
  return stream;
}

}  // namespace hybridcat::eval::sorting
