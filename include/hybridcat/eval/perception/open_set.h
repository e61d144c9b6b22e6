#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hybridcat/eval/perception/evaluation.h"

namespace hybridcat::eval::perception {

/// One point of the open-set trade-off (docs/perception.md, P12): with objects called unknown
/// above novelty `limit`, how many known-color objects keep their right answer and how many
/// objects of other colors are called unknown.
struct OpenSetPoint {
  double limit = 1.0;
  std::size_t known = 0;           ///< objects whose label is one of the classes
  std::size_t known_correct = 0;   ///< of them: answered their class and not called unknown
  std::size_t known_unknown = 0;   ///< of them: called unknown
  std::size_t others = 0;          ///< objects whose label is none of the classes
  std::size_t others_unknown = 0;  ///< of them: called unknown

  double knownCorrectShare() const;
  double othersUnknownShare() const;
};

/// The trade-off at each of `limits`, from the answers' color novelty. An image without an
/// answer counts as a known object answered wrongly, or an other-color object not called
/// unknown. Answers without a novelty (models without a novelty model) are never unknown.
std::vector<OpenSetPoint> openSetCurve(const std::vector<ImageAnswer>& answers,
                                       const std::vector<std::string>& classes,
                                       std::span<const double> limits);

/// The objects of one color, known or not, and how many were called unknown at a limit.
struct UnknownByColor {
  std::string color;  ///< the label, with the render's color range where known ("other blue")
  bool known = false;
  std::size_t objects = 0;
  std::size_t called_unknown = 0;
};

/// Per color (label and, for renders, color range), at novelty `limit`: the classes in their
/// order, then the other colors, each group by name.
std::vector<UnknownByColor> unknownByColor(const std::vector<ImageAnswer>& answers,
                                           const std::vector<std::string>& classes,
                                           double limit);

/// The limits the tables print: from answering almost everything unknown to almost nothing.
std::vector<double> defaultOpenSetLimits();

}  // namespace hybridcat::eval::perception
