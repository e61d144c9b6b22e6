#include "hybridcat/render/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace hybridcat::render {
namespace {

constexpr double kPi = std::numbers::pi;

double uniform(Rng& rng, double from, double to) { return from + (to - from) * rng.uniform01(); }

// Smooth multiplicative noise: a coarse random grid blown up with bicubic interpolation.
cv::Mat lowFrequencyNoise(cv::Size size, int cells, double amplitude, cv::RNG& rng) {
  cv::Mat coarse(cells, cells, CV_32F);
  rng.fill(coarse, cv::RNG::UNIFORM, -amplitude, amplitude);
  cv::Mat fine;
  cv::resize(coarse, fine, size, 0, 0, cv::INTER_CUBIC);
  return fine + 1.0;
}

// The outline in object coordinates (major axis 1 along x, minor axis `aspect` along y).
std::vector<cv::Point2d> unitOutline(const SceneSpec& spec, Rng& shape_rng) {
  std::vector<cv::Point2d> points;
  constexpr int kSteps = 240;
  if (spec.kind == ObjectKind::Apple || spec.kind == ObjectKind::Ball) {
    const bool apple = spec.kind == ObjectKind::Apple;
    const double phase2 = uniform(shape_rng, 0, 2 * kPi);
    const double phase3 = uniform(shape_rng, 0, 2 * kPi);
    const double wobble = apple ? uniform(shape_rng, 0.01, 0.04) : 0.0;
    const double dent = apple ? uniform(shape_rng, 0.03, 0.09) : 0.0;
    for (int i = 0; i < kSteps; ++i) {
      const double t = 2 * kPi * i / kSteps;
      // The apple's dent sits at its top (-y), where the stem is.
      const double from_top = std::remainder(t + kPi / 2, 2 * kPi);
      const double r = 1.0 + wobble * (std::cos(2 * t + phase2) + 0.7 * std::cos(3 * t + phase3)) -
                       dent * std::exp(-from_top * from_top / (0.35 * 0.35));
      points.emplace_back(r * std::cos(t), spec.aspect * r * std::sin(t));
    }
    return points;
  }
  // Rectangle with slightly rounded corners (real blocks are not razor sharp).
  const double rounding = spec.kind == ObjectKind::Block ? 0.06 : 0.04;
  const double hx = 1.0 - rounding;
  const double hy = spec.aspect - rounding;
  const std::array<cv::Point2d, 4> corners{{{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}};
  for (std::size_t c = 0; c < 4; ++c) {
    const double start = static_cast<double>(c) * kPi / 2;
    for (int i = 0; i <= 12; ++i) {
      const double t = start + (kPi / 2) * i / 12;
      points.emplace_back(corners[c].x + rounding * std::cos(t),
                          corners[c].y + rounding * std::sin(t));
    }
  }
  return points;
}

// Per-pixel object coordinates: (u, v) with the major axis along u, scaled by the radius.
cv::Point2d toObject(const SceneSpec& spec, double x, double y) {
  const double dx = (x - spec.center.x) / spec.radius;
  const double dy = (y - spec.center.y) / spec.radius;
  const double c = std::cos(spec.angle);
  const double s = std::sin(spec.angle);
  return {c * dx + s * dy, -s * dx + c * dy};
}

cv::Mat drawBackground(const SceneSpec& spec, cv::RNG& noise_rng) {
  const cv::Size size(spec.width, spec.height);
  cv::Mat background(size, CV_32FC3,
                     cv::Scalar(static_cast<double>(spec.background_bgr[0]),
                                static_cast<double>(spec.background_bgr[1]),
                                static_cast<double>(spec.background_bgr[2])));
  cv::Mat pattern(size, CV_32F, cv::Scalar(1.0));
  switch (spec.background) {
    case Background::Plain:
      break;
    case Background::Wood: {
      const double period = noise_rng.uniform(6.0, 18.0);
      const double angle = noise_rng.uniform(0.0, kPi);
      const cv::Mat warp = lowFrequencyNoise(size, 6, 1.0, noise_rng);
      for (int y = 0; y < spec.height; ++y) {
        auto* row = pattern.ptr<float>(y);
        const auto* w = warp.ptr<float>(y);
        for (int x = 0; x < spec.width; ++x) {
          const double along = x * std::cos(angle) + y * std::sin(angle);
          const double grain =
              std::sin(2 * kPi * (along / period + 0.8 * (static_cast<double>(w[x]) - 1.0)));
          row[x] = static_cast<float>(1.0 + 0.10 * grain);
        }
      }
      break;
    }
    case Background::Cloth: {
      const double period = noise_rng.uniform(3.0, 7.0);
      for (int y = 0; y < spec.height; ++y) {
        auto* row = pattern.ptr<float>(y);
        for (int x = 0; x < spec.width; ++x) {
          row[x] = static_cast<float>(1.0 + 0.07 * std::sin(2 * kPi * x / period) *
                                                std::sin(2 * kPi * y / period));
        }
      }
      break;
    }
    case Background::Paper: {
      cv::Mat grain(size, CV_32F);
      noise_rng.fill(grain, cv::RNG::NORMAL, 1.0, 0.015);
      pattern = grain;
      break;
    }
  }
  pattern = pattern.mul(lowFrequencyNoise(size, 5, 0.05, noise_rng));
  std::vector<cv::Mat> channels;
  cv::split(background, channels);
  for (cv::Mat& channel : channels) channel = channel.mul(pattern);
  cv::merge(channels, background);
  return background;
}

// The outline in image pixels: unitOutline() scaled, rotated and moved to the object's place.
std::vector<cv::Point2d> placedOutline(const SceneSpec& spec, Rng& shape_rng) {
  const double c = std::cos(spec.angle);
  const double s = std::sin(spec.angle);
  std::vector<cv::Point2d> outline = unitOutline(spec, shape_rng);
  for (cv::Point2d& p : outline) {
    p = {spec.center.x + spec.radius * (c * p.x - s * p.y),
         spec.center.y + spec.radius * (s * p.x + c * p.y)};
  }
  return outline;
}

// The object's shaded color and its antialiased coverage in [0, 1].
void drawObject(
    const SceneSpec& spec, Rng& shape_rng, cv::RNG& noise_rng, cv::Mat& color, cv::Mat& coverage) {
  const cv::Size size(spec.width, spec.height);
  std::vector<cv::Point> polygon;
  constexpr int kShift = 4;  // sub-pixel vertex precision for fillPoly
  for (const cv::Point2d& p : placedOutline(spec, shape_rng)) {
    polygon.emplace_back(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
  }
  cv::Mat coverage8 = cv::Mat::zeros(size, CV_8U);
  cv::fillPoly(coverage8, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255),
               cv::LINE_AA, kShift);
  coverage8.convertTo(coverage, CV_32F, 1.0 / 255.0);

  const bool round = spec.kind == ObjectKind::Apple || spec.kind == ObjectKind::Ball;
  const cv::Vec3d light = cv::normalize(
      cv::Vec3d(0.6 * std::cos(spec.light_angle), 0.6 * std::sin(spec.light_angle), 0.8));
  const cv::Vec3d half = cv::normalize(light + cv::Vec3d(0, 0, 1));
  const cv::Mat texture = lowFrequencyNoise(size, 9, round ? 0.07 : 0.03, noise_rng);
  color = cv::Mat::zeros(size, CV_32FC3);
  const cv::Rect box =
      cv::boundingRect(polygon) & cv::Rect(0, 0, spec.width << kShift, spec.height << kShift);
  const cv::Rect pixels(box.x >> kShift, box.y >> kShift, (box.width >> kShift) + 2,
                        (box.height >> kShift) + 2);
  const cv::Rect roi = pixels & cv::Rect(0, 0, spec.width, spec.height);
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    auto* out = color.ptr<cv::Vec3f>(y);
    const auto* tex = texture.ptr<float>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const cv::Point2d uv = toObject(spec, x, y);
      cv::Vec3d normal(0, 0, 1);
      if (round) {
        const double nu = uv.x;
        const double nv = uv.y / spec.aspect;
        const double rr = std::min(0.98, nu * nu + nv * nv);
        normal = cv::normalize(cv::Vec3d(nu, nv, std::sqrt(1.0 - rr)));
      } else {
        // A slight tilt towards the light direction makes flat faces unevenly lit.
        normal = cv::normalize(cv::Vec3d(0.15 * uv.x, 0.15 * uv.y / spec.aspect, 1.0));
      }
      const double diffuse = std::max(0.0, normal.dot(light));
      const double shade = (round ? 0.35 : 0.55) + (round ? 0.7 : 0.5) * diffuse;
      const double specular = spec.highlight *
                              std::pow(std::max(0.0, normal.dot(half)), round ? 60.0 : 8.0) *
                              (round ? 1.0 : 0.25);
      for (int ch = 0; ch < 3; ++ch) {
        out[x][ch] = static_cast<float>(static_cast<double>(spec.surface_bgr[ch]) * shade *
                                            static_cast<double>(tex[x]) +
                                        specular * 0.9);
      }
    }
  }
}

cv::Mat lightField(const SceneSpec& spec, double gradient) {
  cv::Mat field(spec.height, spec.width, CV_32F);
  const double cx = spec.width / 2.0;
  const double cy = spec.height / 2.0;
  const double diag = std::hypot(cx, cy);
  const double lx = std::cos(spec.light_angle);
  const double ly = std::sin(spec.light_angle);
  for (int y = 0; y < spec.height; ++y) {
    auto* row = field.ptr<float>(y);
    for (int x = 0; x < spec.width; ++x) {
      const double along = ((x - cx) * lx + (y - cy) * ly) / diag;
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (diag * diag);
      row[x] = static_cast<float>(spec.intensity * (1.0 + gradient * along) *
                                  (1.0 - spec.vignetting * r2));
    }
  }
  return field;
}

constexpr EnumNames<ObjectKind, 4> kObjectKindNames{"object kind",
                                                    {{{ObjectKind::Apple, "apple"},
                                                      {ObjectKind::Ball, "ball"},
                                                      {ObjectKind::Block, "block"},
                                                      {ObjectKind::Box, "box"}}}};

constexpr EnumNames<Background, 4> kBackgroundNames{"background",
                                                    {{{Background::Plain, "plain"},
                                                      {Background::Wood, "wood"},
                                                      {Background::Cloth, "cloth"},
                                                      {Background::Paper, "paper"}}}};

cv::Vec3f randomBackgroundColor(Background background, Rng& rng) {
  switch (background) {
    case Background::Plain:
      return hsvToBgr(uniform(rng, 0, 360), uniform(rng, 0.0, 0.25), uniform(rng, 0.15, 0.95));
    case Background::Wood:
      // Light woods (pine, oak, beech); dark walnut under a brown object is a failure case
      // of its own (docs/perception.md), not part of the standard set.
      return hsvToBgr(uniform(rng, 24, 42), uniform(rng, 0.2, 0.45), uniform(rng, 0.6, 0.9));
    case Background::Cloth:
      return hsvToBgr(uniform(rng, 0, 360), uniform(rng, 0.05, 0.45), uniform(rng, 0.3, 0.9));
    case Background::Paper:
      return hsvToBgr(uniform(rng, 30, 60), uniform(rng, 0.0, 0.06), uniform(rng, 0.8, 1.0));
  }
  return {0.5f, 0.5f, 0.5f};
}

}  // namespace

const EnumNames<ObjectKind, 4>& enumNames(ObjectKind) { return kObjectKindNames; }
std::string_view toString(ObjectKind kind) { return kObjectKindNames.name(kind); }

std::string_view shapeClassOf(ObjectKind kind) {
  return kind == ObjectKind::Apple || kind == ObjectKind::Ball ? "circular" : "rectangular";
}

const EnumNames<Background, 4>& enumNames(Background) { return kBackgroundNames; }
std::string_view toString(Background background) { return kBackgroundNames.name(background); }

std::optional<Error> SceneOptions::validate() const {
  if (width < 32 || height < 32 || width > 8192 || height > 8192) {
    return Error{ErrorCode::InvalidArgument, "scene size must be between 32 and 8192 pixels"};
  }
  if (!(min_size > 0.02 && min_size <= max_size && max_size <= 0.9)) {
    return Error{ErrorCode::InvalidArgument,
                 "object size range must satisfy 0.02 < min <= max <= 0.9"};
  }
  if (!(hard_case_rate >= 0 && hard_case_rate <= 1) || !(jpeg_rate >= 0 && jpeg_rate <= 1)) {
    return Error{ErrorCode::InvalidArgument, "rates must be in [0, 1]"};
  }
  return std::nullopt;
}

SceneSpec randomScene(ObjectKind kind, ColorClass color, const SceneOptions& options, Rng& rng) {
  SceneSpec spec;
  spec.kind = kind;
  spec.color = color;
  spec.width = options.width;
  spec.height = options.height;
  const bool hard = rng.bernoulli(options.hard_case_rate);
  // Hard scenes elongate a round object or, with hand-drawn ranges, redraw the color until it
  // falls in a hard range. The survey palette has its borderline colors ("brownish red",
  // "greenish yellow", "pale green") among its names already, at the survey's own frequency.
  const bool round = kind == ObjectKind::Apple || kind == ObjectKind::Ball;
  const bool hard_shape = hard && round && rng.bernoulli(0.4);
  const bool hard_range = hard && !hard_shape && options.palette == Palette::Ranges;
  std::string_view range;
  spec.surface_bgr = sampleSurfaceColor(color, options.palette, rng, &range);
  for (int tries = 0; hard_range && range == "typical" && tries < 20; ++tries) {
    spec.surface_bgr = sampleSurfaceColor(color, options.palette, rng, &range);
  }
  spec.color_range = std::string(range);
  spec.background = static_cast<Background>(rng.uniformIndex(4));
  spec.background_bgr = randomBackgroundColor(spec.background, rng);

  const double shorter = std::min(options.width, options.height);
  const double diameter = shorter * uniform(rng, options.min_size, options.max_size);
  spec.radius = diameter / 2.0;
  switch (kind) {
    case ObjectKind::Apple:
      spec.aspect = uniform(rng, 0.86, 1.0);
      break;
    case ObjectKind::Ball:
      spec.aspect = uniform(rng, 0.94, 1.0);
      break;
    case ObjectKind::Block:
      spec.aspect = uniform(rng, 0.65, 1.0);
      break;
    case ObjectKind::Box:
      spec.aspect = uniform(rng, 0.35, 0.65);
      break;
  }
  if (hard_shape) {
    spec.elongated = true;
    spec.aspect = uniform(rng, 0.55, 0.75);
  }
  spec.angle = uniform(rng, 0, kPi);
  // Rectangles reach out to their corners; round outlines wobble a few percent.
  const double reach = round ? 1.05 : std::hypot(1.0, spec.aspect);
  const double margin = spec.radius * reach + shorter * 0.03;
  spec.center = {uniform(rng, margin, options.width - margin),
                 uniform(rng, margin, options.height - margin)};
  spec.light_angle = uniform(rng, 0, 2 * kPi);
  spec.intensity = uniform(rng, 0.6, 1.25);
  for (int ch = 0; ch < 3; ++ch) spec.cast[ch] = static_cast<float>(uniform(rng, 0.93, 1.07));
  spec.vignetting = uniform(rng, 0.0, 0.45);
  spec.shadow = uniform(rng, 0.1, 0.5);
  spec.highlight = uniform(rng, 0.0, 0.6);
  spec.blur_sigma = rng.bernoulli(0.5) ? uniform(rng, 0.3, 1.6) : 0.0;
  spec.noise_sigma = uniform(rng, 0.0, 0.03);
  spec.jpeg_quality =
      rng.bernoulli(options.jpeg_rate) ? 35 + static_cast<int>(rng.uniformIndex(61)) : 0;
  spec.texture_seed = rng.engine()();
  return spec;
}

std::vector<cv::Point2d> objectOutline(const SceneSpec& spec) {
  Rng shape_rng(spec.texture_seed);
  return placedOutline(spec, shape_rng);
}

RenderedObjects renderObjects(const SceneSpec& table, const std::vector<SceneSpec>& objects) {
  // One random stream for the table and, in drawing order, every object: a single object
  // whose seed is the table's draws exactly what renderScene() always drew.
  cv::RNG noise_rng(table.texture_seed);
  const double gradient = noise_rng.uniform(0.0, 0.35);
  cv::Mat background = drawBackground(table, noise_rng);
  const cv::Size size(table.width, table.height);

  std::vector<cv::Mat> colors(objects.size());
  std::vector<cv::Mat> coverages(objects.size());
  cv::Mat darkening(size, CV_32F, cv::Scalar(1.0));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const SceneSpec& spec = objects[i];
    Rng shape_rng(spec.texture_seed);
    drawObject(spec, shape_rng, noise_rng, colors[i], coverages[i]);

    // The cast shadow: the silhouette moved away from the light, softened, darkening the
    // table.
    const double offset = spec.radius * noise_rng.uniform(0.08, 0.25);
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -offset * std::cos(spec.light_angle), 0,
                           1, -offset * std::sin(spec.light_angle));
    cv::Mat shadow;
    cv::warpAffine(coverages[i], shadow, shift, size);
    // A soft shadow has no fine detail: blurred at a quarter of the size, then enlarged.
    const double softness = std::max(1.0, spec.radius * 0.15);
    cv::Mat small_shadow;
    cv::resize(shadow, small_shadow, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
    cv::GaussianBlur(small_shadow, small_shadow, cv::Size(), std::max(0.5, softness / 4));
    cv::resize(small_shadow, shadow, size, 0, 0, cv::INTER_LINEAR);
    if (i == 0) {
      darkening = 1.0 - spec.shadow * shadow;
    } else {
      darkening = darkening.mul(1.0 - spec.shadow * shadow);
    }
  }

  cv::Mat light = lightField(table, gradient);
  // Auto exposure: a camera does not let the brightest part of the table burn out to white.
  double brightest = 0;
  for (int ch = 0; ch < 3; ++ch) {
    brightest = std::max(brightest, static_cast<double>(table.background_bgr[ch] * table.cast[ch]));
  }
  double light_max = 0;
  cv::minMaxLoc(light, nullptr, &light_max);
  const double exposure = 0.97 / (brightest * light_max * 1.1);
  if (exposure < 1.0) light *= exposure;
  // The table darkened by the shadows, then every object over what lies beneath it.
  cv::Mat surface(size, CV_32FC3);
  for (int y = 0; y < surface.rows; ++y) {
    const auto* bg = background.ptr<cv::Vec3f>(y);
    const auto* dark = darkening.ptr<float>(y);
    auto* out = surface.ptr<cv::Vec3f>(y);
    for (int x = 0; x < surface.cols; ++x) {
      for (int ch = 0; ch < 3; ++ch) out[x][ch] = bg[x][ch] * dark[x];
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (int y = 0; y < surface.rows; ++y) {
      const auto* obj = colors[i].ptr<cv::Vec3f>(y);
      const auto* alpha = coverages[i].ptr<float>(y);
      auto* out = surface.ptr<cv::Vec3f>(y);
      for (int x = 0; x < surface.cols; ++x) {
        if (alpha[x] == 0.0f) continue;
        for (int ch = 0; ch < 3; ++ch) {
          out[x][ch] = out[x][ch] * (1.0f - alpha[x]) + obj[x][ch] * alpha[x];
        }
      }
    }
  }
  cv::Mat image(size, CV_32FC3);
  for (int y = 0; y < image.rows; ++y) {
    const auto* in = surface.ptr<cv::Vec3f>(y);
    const auto* lit = light.ptr<float>(y);
    auto* out = image.ptr<cv::Vec3f>(y);
    for (int x = 0; x < image.cols; ++x) {
      for (int ch = 0; ch < 3; ++ch) out[x][ch] = in[x][ch] * lit[x] * table.cast[ch];
    }
  }
  if (table.blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(), table.blur_sigma);
  if (table.noise_sigma > 0) {
    cv::Mat noise(image.size(), CV_32FC3);
    noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, table.noise_sigma);
    image += noise;
  }
  RenderedObjects rendered;
  image.convertTo(rendered.image, CV_8UC3, 255.0);  // saturates to [0, 255]
  if (table.jpeg_quality > 0) {
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", rendered.image, jpeg, {cv::IMWRITE_JPEG_QUALITY, table.jpeg_quality});
    rendered.image = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  }
  // What is visible of each object: its own coverage less that of every object above it.
  cv::Mat above = cv::Mat::zeros(size, CV_8U);
  rendered.masks.resize(objects.size());
  for (std::size_t i = objects.size(); i-- > 0;) {
    cv::Mat own;
    cv::compare(coverages[i], 0.5, own, cv::CMP_GT);
    rendered.masks[i] = own & ~above;
    above |= own;
  }
  return rendered;
}

RenderedScene renderScene(const SceneSpec& spec) {
  RenderedObjects rendered = renderObjects(spec, {spec});
  return {std::move(rendered.image), std::move(rendered.masks.front())};
}

}  // namespace hybridcat::render
