#include "hybridcat/eval/sorting_scenario.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hybridcat/eval/image_objects.h"

namespace hybridcat::eval {
namespace {

constexpr std::array<std::string_view, kSortingTypeCount> kTypeNames{
    "red-apple", "green-apple", "brown-apple", "red-block", "green-block", "yellow-block"};
// Color index (red, green, yellow, brown) and shape index (circular, rectangular) per type.
constexpr std::array<std::size_t, kSortingTypeCount> kColor{0, 1, 3, 0, 1, 2};
constexpr std::array<std::size_t, kSortingTypeCount> kShape{0, 0, 0, 1, 1, 1};
constexpr std::size_t kColorWidth = 4;
constexpr std::size_t kShapeWidth = 2;

std::size_t index(SortingType type) { return static_cast<std::size_t>(type); }

// One uncertain feature: the true characteristic at `truth` among `width`, written at `out`.
void uncertainFeature(std::size_t truth, std::size_t width, Rng& rng, double* out) {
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
}

}  // namespace

std::string_view toString(SortingType type) { return kTypeNames[index(type)]; }

std::optional<SortingType> parseSortingType(std::string_view name) {
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    if (kTypeNames[i] == name) return static_cast<SortingType>(i);
  }
  return std::nullopt;
}

knowledge::ActionId correctAction(SortingType type) {
  // ActionSet::sortingScenario(): toy-box 0, fruit-basket 1, rubbish-bin 2.
  switch (type) {
    case SortingType::RedApple:
    case SortingType::GreenApple:
      return 1;
    case SortingType::BrownApple:
      return 2;
    case SortingType::RedBlock:
    case SortingType::GreenBlock:
    case SortingType::YellowBlock:
      return 0;
  }
  return 0;
}

std::string_view toString(SortingVariant variant) {
  switch (variant) {
    case SortingVariant::Exact:
      return "exact";
    case SortingVariant::Uncertain:
      return "uncertain";
    case SortingVariant::Images:
      return "images";
  }
  return "?";
}

Result<SortingVariant> parseSortingVariant(std::string_view name) {
  for (auto variant : {SortingVariant::Exact, SortingVariant::Uncertain, SortingVariant::Images}) {
    if (toString(variant) == name) return variant;
  }
  return Error{ErrorCode::InvalidArgument,
               "unknown variant '" + std::string(name) + "' (known: exact, uncertain, images)"};
}

std::vector<double> exactFeatures(SortingType type) {
  std::vector<double> values(kColorWidth + kShapeWidth, 0.0);
  values[kColor[index(type)]] = 1.0;
  values[kColorWidth + kShape[index(type)]] = 1.0;
  return values;
}

std::vector<double> uncertainFeatures(SortingType type, Rng& rng) {
  std::vector<double> values(kColorWidth + kShapeWidth, 0.0);
  uncertainFeature(kColor[index(type)], kColorWidth, rng, values.data());
  uncertainFeature(kShape[index(type)], kShapeWidth, rng, values.data() + kColorWidth);
  return values;
}

std::optional<Error> SortingScenarioOptions::validate() const {
  if (objects == 0) return Error{ErrorCode::InvalidArgument, "objects must be at least 1"};
  double sum = 0.0;
  for (double f : frequencies) {
    if (!(f >= 0.0) || !std::isfinite(f)) {
      return Error{ErrorCode::InvalidArgument, "type frequencies must be finite and >= 0"};
    }
    sum += f;
  }
  if (sum <= 0.0) return Error{ErrorCode::InvalidArgument, "type frequencies are all 0"};
  return std::nullopt;
}

std::array<std::size_t, kSortingTypeCount> typeCounts(const SortingScenarioOptions& options) {
  const double sum = std::accumulate(options.frequencies.begin(), options.frequencies.end(), 0.0);
  std::array<std::size_t, kSortingTypeCount> counts{};
  std::array<double, kSortingTypeCount> remainder{};
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    const double exact = static_cast<double>(options.objects) * options.frequencies[i] / sum;
    counts[i] = static_cast<std::size_t>(std::floor(exact));
    remainder[i] = exact - std::floor(exact);
    assigned += counts[i];
  }
  // Largest remainder first, the earlier type on a tie.
  std::array<std::size_t, kSortingTypeCount> order{0, 1, 2, 3, 4, 5};
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t k = 0; assigned < options.objects; ++k, ++assigned) ++counts[order[k]];
  return counts;
}

std::vector<SortingType> multisetTypes(const SortingScenarioOptions& options) {
  std::vector<SortingType> types;
  const auto counts = typeCounts(options);
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    types.insert(types.end(), counts[i], static_cast<SortingType>(i));
  }
  return types;
}

Result<ObjectStream> makeSortingMultiset(const SortingScenarioOptions& options, Rng& rng) {
  if (auto error = options.validate()) return *error;
  if (options.variant == SortingVariant::Images) return makeImageMultiset(options, rng);
  ObjectStream stream{
      knowledge::Schema::sortingScenario(), knowledge::ActionSet::sortingScenario(), {}};
  for (SortingType type : multisetTypes(options)) {
    StreamItem item;
    item.type = std::string(toString(type));
    item.correct_action = correctAction(type);
    item.values = options.variant == SortingVariant::Exact ? exactFeatures(type)
                                                           : uncertainFeatures(type, rng);
    stream.items.push_back(std::move(item));
  }
  return stream;
}

ObjectStream shuffled(const ObjectStream& stream, Rng& rng) {
  ObjectStream out = stream;
  for (std::size_t i = out.items.size(); i > 1; --i) {
    const std::size_t j = rng.uniformIndex(i);
    std::swap(out.items[i - 1], out.items[j]);
  }
  return out;
}

}  // namespace hybridcat::eval
