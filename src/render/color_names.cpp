#include "hybridcat/render/color_names.h"

#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hybridcat/imaging/lab_tables.h"

namespace hybridcat::render {
namespace {

constexpr NamedColor kSurvey[] = {
#include "survey_colors.inc"
};

cv::Vec3f labOf(cv::Vec3f bgr) {
  const cv::Mat pixel(1, 1, CV_32FC3, &bgr);
  cv::Mat lab;
  cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  return lab.at<cv::Vec3f>(0, 0);
}

cv::Vec3f bgrOfLab(cv::Vec3f lab) {
  const cv::Mat pixel(1, 1, CV_32FC3, &lab);
  cv::Mat bgr;
  cv::cvtColor(pixel, bgr, cv::COLOR_Lab2BGR);
  return bgr.at<cv::Vec3f>(0, 0);
}

// The survey in L*a*b*, with each name's class, and for each class the indices of its colors.
struct SurveyTable {
  std::vector<cv::Vec3f> lab;
  std::vector<ColorClass> classes;
  std::array<std::vector<std::size_t>, kKnownColorCount> members;

  SurveyTable() {
    // OpenCV's lookup tables for both conversions are built here, once: a function-local
    // static is initialised under a lock, so no two threads build them (lab_tables.h).
    imaging::ensureLabTables();
    for (std::size_t i = 0; i < std::size(kSurvey); ++i) {
      lab.push_back(labOf(kSurvey[i].bgr()));
      classes.push_back(classOfColorName(kSurvey[i].name));
      const auto index = static_cast<std::size_t>(classes.back());
      if (index < kKnownColorCount) members[index].push_back(i);
    }
    (void)bgrOfLab(lab.front());
  }

  std::size_t nearest(const cv::Vec3f& to) const {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < lab.size(); ++i) {
      const double distance = cv::norm(lab[i] - to, cv::NORM_L2SQR);
      if (distance < best_distance) best = i, best_distance = distance;
    }
    return best;
  }
};

// Delta E between a point and its round trip through sRGB above which it lay outside sRGB.
constexpr double kRoundTripTolerance = 0.5;

const SurveyTable& table() {
  static const SurveyTable instance;
  return instance;
}

}  // namespace

std::span<const NamedColor> surveyColors() { return kSurvey; }

ColorClass classOfColorName(std::string_view name) {
  const auto space = name.rfind(' ');
  const std::string_view last = space == std::string_view::npos ? name : name.substr(space + 1);
  return enumNames(ColorClass{}).find(last).value_or(ColorClass::Other);
}

const NamedColor& nearestSurveyColor(const cv::Vec3f& bgr) {
  return kSurvey[table().nearest(labOf(bgr))];
}

cv::Vec3f sampleSurveyColor(ColorClass color, Rng& rng, std::string_view* name) {
  const SurveyTable& survey = table();
  const auto& members = survey.members.at(static_cast<std::size_t>(color));
  const std::size_t start = members[rng.uniformIndex(members.size())];
  if (name != nullptr) *name = kSurvey[start].name;
  // Rejection sampling inside the ball. The survey color itself is the fallback, for 1 to 3%
  // of the draws: colors at the edge of sRGB, where most of the ball lies outside it.
  constexpr int kTries = 64;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    cv::Vec3f offset;
    for (int ch = 0; ch < 3; ++ch) offset[ch] = static_cast<float>(2 * rng.uniform01() - 1);
    if (offset.dot(offset) > 1.0f) continue;
    const cv::Vec3f lab = survey.lab[start] + offset * static_cast<float>(kSurveyJitter);
    // OpenCV clips a color outside sRGB into it; such a point comes back elsewhere and is
    // dropped. The class is judged on the color returned: even inside sRGB the round trip
    // moves it a little, enough to cross a boundary between two names.
    const cv::Vec3f bgr = bgrOfLab(lab);
    const cv::Vec3f back = labOf(bgr);
    if (cv::norm(back - lab) > kRoundTripTolerance) continue;
    if (survey.classes[survey.nearest(back)] == color) return bgr;
  }
  return kSurvey[start].bgr();
}

}  // namespace hybridcat::render
