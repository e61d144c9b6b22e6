#include "hybridcat/render/table_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace hybridcat::render {
namespace {

constexpr EnumNames<Placement, 3> kPlacementNames{"placement",
                                                  {{{Placement::Apart, "apart"},
                                                    {Placement::Touching, "touching"},
                                                    {Placement::Occluding, "occluding"}}}};

// The object's pixels as the renderer covers them by more than half (fillPoly without
// antialiasing fills what lies inside the outline).
cv::Mat filledOutline(const SceneSpec& spec) {
  constexpr int kShift = 4;
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& p : objectOutline(spec)) {
    polygon.emplace_back(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
  }
  cv::Mat mask = cv::Mat::zeros(spec.height, spec.width, CV_8U);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_8,
               kShift);
  return mask;
}

// Whether the whole outline lies at least `margin` pixels inside the image.
bool insideImage(const SceneSpec& spec, double margin) {
  for (const cv::Point2d& p : objectOutline(spec)) {
    if (p.x < margin || p.y < margin || p.x > spec.width - 1 - margin ||
        p.y > spec.height - 1 - margin) {
      return false;
    }
  }
  return true;
}

// The objects placed so far, with their filled outlines and what is still visible of each.
struct Table {
  std::vector<SceneSpec> objects;
  std::vector<Placement> placements;
  std::vector<cv::Mat> filled;
  std::vector<cv::Mat> visible;
};

int overlap(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a & b); }

// A candidate at `center` may be placed when it lies inside the image, keeps `gap` pixels from
// every object but `neighbour` (none when -1), and leaves every object at least
// 1 - max_hidden of its area visible.
bool fits(const Table& table,
          const SceneSpec& candidate,
          const cv::Mat& filled,
          int neighbour,
          double gap,
          double margin,
          double max_hidden) {
  if (!insideImage(candidate, margin)) return false;
  cv::Mat grown;
  const int size = 2 * static_cast<int>(std::ceil(gap)) + 1;
  cv::dilate(filled, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
  for (std::size_t j = 0; j < table.objects.size(); ++j) {
    if (static_cast<int>(j) == neighbour) {
      const double area = cv::countNonZero(table.filled[j]);
      const double left = cv::countNonZero(table.visible[j] & ~filled);
      if (left < (1.0 - max_hidden) * area) return false;
    } else if (overlap(grown, table.filled[j]) > 0) {
      return false;
    }
  }
  return true;
}

// Moves `spec` towards `neighbour` along `direction` from where they are clearly apart to
// where the share of the neighbour's area it covers first reaches `hidden` (0: first contact),
// by bisection of the distance between their centres.
void slideAgainst(SceneSpec& spec,
                  const SceneSpec& neighbour,
                  const cv::Mat& neighbour_filled,
                  double direction,
                  double hidden) {
  const double area = cv::countNonZero(neighbour_filled);
  const double needed = std::max(1.0, hidden * area);
  double far = 1.6 * (spec.radius + neighbour.radius) + 2.0;
  double near = 0.0;
  auto at = [&](double distance) {
    spec.center = {neighbour.center.x + distance * std::cos(direction),
                   neighbour.center.y + distance * std::sin(direction)};
  };
  for (int step = 0; step < 14; ++step) {
    const double middle = 0.5 * (far + near);
    at(middle);
    if (overlap(filledOutline(spec), neighbour_filled) >= needed) {
      near = middle;
    } else {
      far = middle;
    }
  }
  at(near);
}

void place(Table& table, SceneSpec spec, Placement placement, const cv::Mat& filled) {
  for (std::size_t j = 0; j < table.objects.size(); ++j) table.visible[j] &= ~filled;
  table.objects.push_back(std::move(spec));
  table.placements.push_back(placement);
  table.filled.push_back(filled);
  table.visible.push_back(filled.clone());
}

double uniform(Rng& rng, double from, double to) { return from + (to - from) * rng.uniform01(); }

}  // namespace

const EnumNames<Placement, 3>& enumNames(Placement) { return kPlacementNames; }
std::string_view toString(Placement placement) { return kPlacementNames.name(placement); }

std::optional<Error> TableSceneOptions::validate() const {
  if (auto error = scene.validate()) return error;
  if (min_objects < 1 || max_objects < min_objects || max_objects > 16) {
    return Error{ErrorCode::InvalidArgument,
                 "the number of objects must satisfy 1 <= min <= max <= 16"};
  }
  if (!(touching_rate >= 0 && touching_rate <= 1) ||
      !(occluding_rate >= 0 && occluding_rate <= 1)) {
    return Error{ErrorCode::InvalidArgument, "touching and occluding rates must be in [0, 1]"};
  }
  if (!(max_hidden > 0 && max_hidden <= 0.6)) {
    return Error{ErrorCode::InvalidArgument, "max_hidden must be in (0, 0.6]"};
  }
  return std::nullopt;
}

TableSceneSpec randomTableScene(const TableSceneOptions& options, Rng& rng) {
  const SceneOptions& scene = options.scene;
  const auto colors = static_cast<std::uint64_t>(options.with_other ? 5 : 4);
  auto drawObject = [&] {
    const auto kind = static_cast<ObjectKind>(rng.uniformIndex(4));
    const auto color = static_cast<ColorClass>(rng.uniformIndex(colors));
    return randomScene(kind, color, scene, rng);
  };
  TableSceneSpec result;
  // The table's own object fields are never drawn; its background, light and camera are
  // those of an ordinary scene.
  result.table = drawObject();
  const auto choices = static_cast<std::uint64_t>(options.max_objects - options.min_objects) + 1;
  const int count = options.min_objects + static_cast<int>(rng.uniformIndex(choices));
  const double shorter = std::min(scene.width, scene.height);
  const double gap = 0.02 * shorter;
  const double margin = 0.01 * shorter;
  Table table;
  for (int i = 0; i < count; ++i) {
    SceneSpec spec = drawObject();
    spec.light_angle = result.table.light_angle;
    Placement wanted = Placement::Apart;
    if (!table.objects.empty()) {
      if (rng.bernoulli(options.occluding_rate)) {
        wanted = Placement::Occluding;
      } else if (rng.bernoulli(options.touching_rate)) {
        wanted = Placement::Touching;
      }
    }
    bool placed = false;
    constexpr int kTries = 40;
    for (int attempt = 0; attempt < kTries && wanted != Placement::Apart && !placed; ++attempt) {
      const auto neighbour = static_cast<int>(rng.uniformIndex(table.objects.size()));
      const auto n = static_cast<std::size_t>(neighbour);
      const double hidden =
          wanted == Placement::Occluding ? uniform(rng, 0.08, options.max_hidden) : 0.0;
      slideAgainst(spec, table.objects[n], table.filled[n], uniform(rng, 0, 2 * std::numbers::pi),
                   hidden);
      const cv::Mat filled = filledOutline(spec);
      if (fits(table, spec, filled, neighbour, gap, margin, options.max_hidden)) {
        place(table, spec, wanted, filled);
        placed = true;
      }
    }
    for (int attempt = 0; attempt < kTries && !placed; ++attempt) {
      const double reach = spec.radius * 1.5;
      spec.center = {uniform(rng, reach, scene.width - reach),
                     uniform(rng, reach, scene.height - reach)};
      const cv::Mat filled = filledOutline(spec);
      if (fits(table, spec, filled, -1, gap, margin, options.max_hidden)) {
        place(table, spec, Placement::Apart, filled);
        placed = true;
      }
    }
  }
  result.objects = std::move(table.objects);
  result.placements = std::move(table.placements);
  return result;
}

TableSceneSpec tableDatasetScene(std::uint64_t seed,
                                 std::size_t index,
                                 const TableSceneOptions& options) {
  Rng rng(Rng::derive(seed, index));
  return randomTableScene(options, rng);
}

RenderedObjects renderTableScene(const TableSceneSpec& spec) {
  return renderObjects(spec.table, spec.objects);
}

}  // namespace hybridcat::render
