#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/render/color_classes.h"

namespace hybridcat::render {

/// What kind of object a scene shows. Apples and balls are circular, blocks and boxes
/// rectangular (the paper's shape classes).
enum class ObjectKind { Apple, Ball, Block, Box };

/// "apple", "ball", "block", "box".
std::string_view toString(ObjectKind kind);
/// The names of its values (core/enum_names.h): fromString<ObjectKind>(name) parses one.
const EnumNames<ObjectKind, 4>& enumNames(ObjectKind);
/// "circular" or "rectangular".
std::string_view shapeClassOf(ObjectKind kind);

/// The surface the object lies on.
enum class Background { Plain, Wood, Cloth, Paper };
std::string_view toString(Background background);
const EnumNames<Background, 4>& enumNames(Background);

/// How much a rendered scene varies. Every draw comes from the scene's Rng, so a seed gives
/// the same image on every run.
struct SceneOptions {
  int width = 640;   ///< pixels, >= 32
  int height = 480;  ///< pixels, >= 32
  /// Object diameter as a fraction of the shorter image side, drawn uniformly in this range.
  double min_size = 0.25;
  double max_size = 0.6;
  /// What the four colors mean (color_classes.h). The shipped models are trained on Ranges:
  /// under Survey the paper's a/b features cannot tell people's browns from their yellows
  /// (docs/perception.md).
  Palette palette = Palette::Ranges;
  /// Probability that the scene gets one of the hard cases: for circular objects an elongated
  /// oval, and under Palette::Ranges a hard color range (orange-red, dull red, pale green,
  /// dark brown...).
  double hard_case_rate = 0.3;
  /// Probability of saving through JPEG (quality drawn in [35, 95]).
  double jpeg_rate = 0.6;

  std::optional<Error> validate() const;
};

/// Everything drawn for one scene; render() turns it into pixels deterministically.
struct SceneSpec {
  ObjectKind kind = ObjectKind::Apple;
  ColorClass color = ColorClass::Red;
  std::string color_range;  ///< the range (Palette::Ranges) or survey color name it came from
  cv::Vec3f surface_bgr;    ///< object albedo, BGR in [0, 1]
  Background background = Background::Plain;
  cv::Vec3f background_bgr;
  cv::Point2d center;        ///< pixels
  double radius = 50;        ///< half the object's larger extent, pixels
  double aspect = 1.0;       ///< minor/major axis ratio in (0, 1]
  double angle = 0.0;        ///< object rotation, radians
  double light_angle = 0.0;  ///< direction the light comes from, radians in the image plane
  double intensity = 1.0;    ///< overall light level
  cv::Vec3f cast{1, 1, 1};   ///< per-channel light color multiplier
  double vignetting = 0.0;   ///< darkening at the corners, [0, 1)
  double shadow = 0.0;       ///< cast shadow darkness, [0, 1)
  double highlight = 0.0;    ///< specular highlight strength, [0, 1]
  double blur_sigma = 0.0;   ///< Gaussian blur, pixels
  double noise_sigma = 0.0;  ///< sensor noise, in [0, 1] intensity units
  int jpeg_quality = 0;      ///< 0: no JPEG round trip
  bool elongated = false;    ///< an elongated oval (hard case for circular objects)
  std::uint64_t texture_seed = 0;
  int width = 640;
  int height = 480;
};

/// Draws a random scene of `kind` and `color`.
SceneSpec randomScene(ObjectKind kind, ColorClass color, const SceneOptions& options, Rng& rng);

/// A rendered scene: 8-bit BGR image and the true object mask (255 inside).
struct RenderedScene {
  cv::Mat image;
  cv::Mat mask;
};

RenderedScene renderScene(const SceneSpec& spec);

/// Several objects on one table, each with the mask of what is visible of it (255 inside).
struct RenderedObjects {
  cv::Mat image;
  std::vector<cv::Mat> masks;
};

/// Renders `objects` in order, each over those before it, on the table of `table`: its
/// background, light, camera (blur, noise, JPEG) and texture seed; its object fields are unused.
/// Every object casts its own shadow on the table. renderScene(spec) is
/// renderObjects(spec, {spec}).
RenderedObjects renderObjects(const SceneSpec& table, const std::vector<SceneSpec>& objects);

/// The object's outline in image pixels, as renderScene() fills it.
std::vector<cv::Point2d> objectOutline(const SceneSpec& spec);

}  // namespace hybridcat::render
