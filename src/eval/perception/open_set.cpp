#include "hybridcat/eval/perception/open_set.h"

#include <algorithm>
#include <limits>

namespace hybridcat::eval::perception {
namespace {

bool isKnown(const std::vector<std::string>& classes, const std::string& label) {
  return std::find(classes.begin(), classes.end(), label) != classes.end();
}

bool calledUnknown(const ImageAnswer& answer, double limit) {
  return !answer.color_answer.empty() && answer.color_novelty && *answer.color_novelty > limit;
}

double share(std::size_t part, std::size_t whole) {
  return whole == 0 ? std::numeric_limits<double>::quiet_NaN()
                    : static_cast<double>(part) / static_cast<double>(whole);
}

}  // namespace

double OpenSetPoint::knownCorrectShare() const { return share(known_correct, known); }
double OpenSetPoint::othersUnknownShare() const { return share(others_unknown, others); }

std::vector<OpenSetPoint> openSetCurve(const std::vector<ImageAnswer>& answers,
                                       const std::vector<std::string>& classes,
                                       std::span<const double> limits) {
  std::vector<OpenSetPoint> curve;
  for (double limit : limits) {
    OpenSetPoint point;
    point.limit = limit;
    for (const ImageAnswer& answer : answers) {
      if (answer.color.empty()) continue;
      const bool unknown = calledUnknown(answer, limit);
      if (isKnown(classes, answer.color)) {
        ++point.known;
        point.known_unknown += unknown;
        point.known_correct += !unknown && answer.color_answer == answer.color;
      } else {
        ++point.others;
        point.others_unknown += unknown;
      }
    }
    curve.push_back(point);
  }
  return curve;
}

std::vector<UnknownByColor> unknownByColor(const std::vector<ImageAnswer>& answers,
                                           const std::vector<std::string>& classes,
                                           double limit) {
  std::vector<UnknownByColor> groups;
  for (const ImageAnswer& answer : answers) {
    if (answer.color.empty()) continue;
    std::string name = answer.color;
    if (!answer.color_detail.empty()) name += " " + answer.color_detail;
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const UnknownByColor& g) { return g.color == name; });
    if (group == groups.end()) {
      groups.push_back({name, isKnown(classes, answer.color), 0, 0});
      group = groups.end() - 1;
    }
    ++group->objects;
    group->called_unknown += calledUnknown(answer, limit);
  }
  // The classes in their order, then the other colors, each by name.
  const auto rank = [&](const UnknownByColor& g) {
    const auto label = g.color.substr(0, g.color.find(' '));
    return static_cast<std::size_t>(std::find(classes.begin(), classes.end(), label) -
                                    classes.begin());
  };
  std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.color < b.color;
  });
  return groups;
}

std::vector<double> defaultOpenSetLimits() { return {0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 3.0}; }

}  // namespace hybridcat::eval::perception
