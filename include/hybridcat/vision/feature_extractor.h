#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/result.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat::vision {

/// One feature's subsymbolic front end (paper: "Feature extraction": one component per
/// feature, independent of the others, so they can run in parallel and other sensors or
/// features can be added). It turns a segmented object into the input vector of that
/// feature's classifier. Implementations are stateless and safe to call from several threads.
class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  /// The feature's name, as in the knowledge schema ("color", "shape").
  virtual std::string_view name() const = 0;
  /// Length of the vector extract() returns.
  virtual int inputCount() const = 0;
  /// The classifier inputs for the object of `segmentation`.
  virtual Result<std::vector<float>> extract(const Segmentation& segmentation) const = 0;
};

/// Which L*a*b* channels the color inputs keep.
enum class ColorInputs {
  /// a and b, L dropped: the paper's 8 inputs. The default.
  AB,
  /// a and b as above, then L of the same four quarters: 12 inputs. Beyond the paper, for
  /// asking what lightness adds (a light brown and a yellow differ mostly in L);
  /// docs/perception.md measures it.
  ABL,
};
/// "ab", "abl".
std::string_view toString(ColorInputs inputs);
/// The names of its values (core/enum_names.h): fromString<ColorInputs>(name) parses one.
const EnumNames<ColorInputs, 2>& enumNames(ColorInputs);
/// The number of inputs ColorQuarterExtractor gives: 8 or 12.
int colorInputCount(ColorInputs inputs);
/// The ColorInputs that give `count` inputs, if any.
std::optional<ColorInputs> colorInputsWithCount(int count);

/// The paper's color inputs: the a and b channels of L*a*b, in OpenCV's 8-bit scaling
/// (a + 128 and b + 128, so neutral grey is 128 and every value lies in [0, 255]), averaged
/// over the object's pixels in each quarter of the upright bounding box. Order: a and b of
/// the top-left, top-right, bottom-left, bottom-right quarter; with ColorInputs::ABL then L
/// (0 to 255) of the same quarters. A quarter without object pixels takes the whole
/// object's average.
class ColorQuarterExtractor final : public FeatureExtractor {
 public:
  explicit ColorQuarterExtractor(ColorInputs inputs = ColorInputs::AB) : inputs_(inputs) {}
  std::string_view name() const override { return "color"; }
  int inputCount() const override { return colorInputCount(inputs_); }
  Result<std::vector<float>> extract(const Segmentation& segmentation) const override;

 private:
  ColorInputs inputs_;
};

/// Where color novelty is measured (docs/perception.md, P12), as a projection of
/// ColorInputs::ABL's 12 inputs: the object's mean a and mean b over the four quarters, and a
/// tenth of its mean L. Lightness weighs less because the light changes it more than a and b,
/// but it keeps greys, whites and blacks apart from the dark, desaturated browns. 3 x 12,
/// CV_32F.
cv::Mat colorNoveltyProjection();

/// The paper's shape inputs: the object's contour area over the area of its minimum-area
/// rotated rectangle, and over the area of its minimal enclosing circle. Both are in (0, 1]:
/// a disc gives pi/4 and 1, an axis-aligned square 1 and 2/pi.
class ShapeRatioExtractor final : public FeatureExtractor {
 public:
  std::string_view name() const override { return "shape"; }
  int inputCount() const override { return 2; }
  Result<std::vector<float>> extract(const Segmentation& segmentation) const override;
};

}  // namespace hybridcat::vision
