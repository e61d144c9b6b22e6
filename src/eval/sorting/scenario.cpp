#include "hybridcat/eval/sorting/scenario.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hybridcat/eval/sorting/image_objects.h"
#include "hybridcat/eval/sorting/task_family.h"

namespace hybridcat::eval::sorting {
namespace {

constexpr EnumNames<SortingType, kSortingTypeCount> kTypeNames{
    "object type",
    {{{SortingType::RedApple, "red-apple"},
      {SortingType::GreenApple, "green-apple"},
      {SortingType::BrownApple, "brown-apple"},
      {SortingType::RedBlock, "red-block"},
      {SortingType::GreenBlock, "green-block"},
      {SortingType::YellowBlock, "yellow-block"}}}};
// Color index (red, green, yellow, brown) and shape index (circular, rectangular) per type.
constexpr std::array<std::size_t, kSortingTypeCount> kColor{0, 1, 3, 0, 1, 2};
constexpr std::array<std::size_t, kSortingTypeCount> kShape{0, 0, 0, 1, 1, 1};
constexpr std::size_t kColorWidth = 4;
constexpr std::size_t kShapeWidth = 2;

std::size_t index(SortingType type) { return static_cast<std::size_t>(type); }

}  // namespace

const EnumNames<SortingType, kSortingTypeCount>& enumNames(SortingType) { return kTypeNames; }

std::string_view toString(SortingType type) { return kTypeNames.name(type); }

ActionId correctAction(SortingType type) {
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

namespace {
constexpr EnumNames<SortingVariant, 4> kSortingVariantNames{
    "variant",
    {{{SortingVariant::Exact, "exact"},
      {SortingVariant::Uncertain, "uncertain"},
      {SortingVariant::Continuous, "continuous"},
      {SortingVariant::Images, "images"}}}};
}  // namespace

const EnumNames<SortingVariant, 4>& enumNames(SortingVariant) { return kSortingVariantNames; }
std::string_view toString(SortingVariant variant) { return kSortingVariantNames.name(variant); }

std::vector<double> exactFeatures(SortingType type) {
  std::vector<double> values(kColorWidth + kShapeWidth, 0.0);
  values[kColor[index(type)]] = 1.0;
  values[kColorWidth + kShape[index(type)]] = 1.0;
  return values;
}

namespace {
std::vector<double> noisyFeatures(SortingType type, FeatureNoise noise, Rng& rng) {
  std::vector<double> values(kColorWidth + kShapeWidth, 0.0);
  drawFeatureValues(kColor[index(type)], kColorWidth, noise, rng, values.data());
  drawFeatureValues(kShape[index(type)], kShapeWidth, noise, rng, values.data() + kColorWidth);
  return values;
}
}  // namespace

std::vector<double> uncertainFeatures(SortingType type, Rng& rng) {
  return noisyFeatures(type, FeatureNoise::Grid, rng);
}

std::vector<double> continuousFeatures(SortingType type, Rng& rng) {
  return noisyFeatures(type, FeatureNoise::Continuous, rng);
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
  if (!(miscolor >= 0.0 && miscolor <= 1.0)) {
    return Error{ErrorCode::InvalidArgument, "the share of miscolored objects must be in [0, 1]"};
  }
  if (!(second_best >= 0.0 && second_best < 1.0)) {
    return Error{ErrorCode::InvalidArgument,
                 "the reward of the second-best action must be in [0, 1): the correct action's "
                 "is 1"};
  }
  if (miscolor > 0.0 && variant == SortingVariant::Images) {
    return Error{ErrorCode::InvalidArgument,
                 "miscolored objects: the images variant's perception misreads by itself"};
  }
  if (family != "sorting") {
    if (auto found = findTaskFamily(family); !found) return found.error();
    if (variant == SortingVariant::Images) {
      return Error{ErrorCode::InvalidArgument,
                   "task family '" + family + "': the images variant exists only for 'sorting'"};
    }
    if (frequencies != std::array<double, kSortingTypeCount>{1, 1, 1, 1, 1, 1}) {
      return Error{ErrorCode::InvalidArgument,
                   "task family '" + family + "': type frequencies apply to 'sorting' only"};
    }
  }
  return std::nullopt;
}

std::array<std::size_t, kSortingTypeCount> typeCounts(const SortingScenarioOptions& options) {
  const auto counts = largestRemainderCounts(
      std::vector<double>(options.frequencies.begin(), options.frequencies.end()), options.objects);
  std::array<std::size_t, kSortingTypeCount> out{};
  std::copy(counts.begin(), counts.end(), out.begin());
  return out;
}

std::vector<SortingType> multisetTypes(const SortingScenarioOptions& options) {
  std::vector<SortingType> types;
  const auto counts = typeCounts(options);
  for (std::size_t i = 0; i < kSortingTypeCount; ++i) {
    types.insert(types.end(), counts[i], static_cast<SortingType>(i));
  }
  return types;
}

namespace {
constexpr std::string_view kSeenAs = "-seen-";
}  // namespace

bool isMiscolored(std::string_view type) { return type.find(kSeenAs) != std::string_view::npos; }

ObjectStream miscolored(const ObjectStream& stream, double share, Rng& rng) {
  const auto color = stream.schema.findFeature("color");
  if (!color || share <= 0.0) return stream;
  const std::size_t offset = stream.schema.offset(*color);
  const std::size_t width = stream.schema.width(*color);
  const auto& names = stream.schema.feature(*color).characteristics;
  ObjectStream out = stream;
  for (StreamItem& item : out.items) {
    if (rng.uniform01() >= share) continue;
    double* values = item.values.data() + offset;
    const std::size_t truth =
        static_cast<std::size_t>(std::max_element(values, values + width) - values);
    std::size_t wrong = rng.uniformIndex(width - 1);
    if (wrong >= truth) ++wrong;
    std::swap(values[truth], values[wrong]);
    item.type += std::string(kSeenAs) + names.at(wrong);
  }
  return out;
}

ObjectStream withSecondBest(const ObjectStream& stream, double reward) {
  const std::size_t actions = stream.actions.size();
  if (actions < 2) return stream;
  ObjectStream out = stream;
  for (StreamItem& item : out.items) {
    item.rewards.assign(actions, -1.0);
    item.rewards[item.correct_action] = 1.0;
    item.rewards[(item.correct_action + 1) % actions] = reward;
  }
  return out;
}

namespace {
Result<ObjectStream> drawSortingMultiset(const SortingScenarioOptions& options, Rng& rng) {
  if (options.family != "sorting") {
    const auto noise = options.variant == SortingVariant::Exact       ? FeatureNoise::Exact
                       : options.variant == SortingVariant::Uncertain ? FeatureNoise::Grid
                                                                      : FeatureNoise::Continuous;
    return makeFamilyMultiset(findTaskFamily(options.family).value(), options.objects, noise, rng);
  }
  if (options.variant == SortingVariant::Images) return makeImageMultiset(options, rng);
  ObjectStream stream{Schema::sortingScenario(), ActionSet::sortingScenario(), {}};
  for (SortingType type : multisetTypes(options)) {
    StreamItem item;
    item.type = std::string(toString(type));
    item.correct_action = correctAction(type);
    item.values = options.variant == SortingVariant::Exact       ? exactFeatures(type)
                  : options.variant == SortingVariant::Uncertain ? uncertainFeatures(type, rng)
                                                                 : continuousFeatures(type, rng);
    stream.items.push_back(std::move(item));
  }
  return stream;
}
}  // namespace

Result<ObjectStream> makeSortingMultiset(const SortingScenarioOptions& options, Rng& rng) {
  if (auto error = options.validate()) return *error;
  auto stream = drawSortingMultiset(options, rng);
  if (stream && options.second_best > 0.0) stream = withSecondBest(*stream, options.second_best);
  // Drawn after the values, so a stream without miscolored objects is the one drawn before.
  if (stream && options.miscolor > 0.0) return miscolored(*stream, options.miscolor, rng);
  return stream;
}

ObjectStream shuffled(const ObjectStream& stream, Rng& rng) {
  ObjectStream out = stream;
  for (std::size_t i = out.items.size(); i > 1; --i) {
    const std::size_t j = rng.uniformIndex(i);
    std::swap(out.items[i - 1], out.items[j]);
  }
  // Late types: taken out in their drawn order, then each put back no earlier than allowed.
  std::vector<StreamItem> late;
  std::erase_if(out.items, [&late](StreamItem& item) {
    if (item.first_position == 0) return false;
    late.push_back(std::move(item));
    return true;
  });
  for (StreamItem& item : late) {
    const std::size_t earliest = std::min(item.first_position, out.items.size());
    const std::size_t at = earliest + rng.uniformIndex(out.items.size() - earliest + 1);
    out.items.insert(out.items.begin() + static_cast<std::ptrdiff_t>(at), std::move(item));
  }
  return out;
}

}  // namespace hybridcat::eval::sorting
