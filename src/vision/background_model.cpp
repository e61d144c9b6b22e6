#include "background_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace hybridcat::vision::detail {
namespace {

constexpr std::size_t kTerms = 6;     // 1, x, y, x^2, y^2, xy
constexpr std::size_t kChannels = 6;  // L, a, b, then B, G, R

using Basis = std::array<float, kTerms>;
using Surface = std::array<double, kTerms>;

Basis terms(double x, double y) {
  return {1.0f,
          static_cast<float>(x),
          static_cast<float>(y),
          static_cast<float>(x * x),
          static_cast<float>(y * y),
          static_cast<float>(x * y)};
}

double evaluate(const Surface& surface, const Basis& basis) {
  double value = 0;
  for (std::size_t t = 0; t < kTerms; ++t) value += surface[t] * static_cast<double>(basis[t]);
  return value;
}

double median(std::vector<float> values) {
  if (values.empty()) return 0.0;
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return static_cast<double>(*middle);
}

// Floors of the noise scale per Lab channel, in 8-bit Lab units: a perfectly flat synthetic
// border must not make every compression artefact an object.
constexpr std::array<double, 3> kMinSpread{3.0, 1.2, 1.2};
// Lightness counts half as much as chroma when brighter: texture and uneven light vary it most.
constexpr double kBrighteningWeight = 0.5;
// Below this many BGR levels a channel's ratio to the background is noise, not evidence.
constexpr double kShadowNoise = 4.0;
// Cast shadows under room light keep at least this share of the light; anything darker that
// keeps the table's chromaticity is a dark object of the table's hue (a brown apple on wood).
constexpr float kDarkestShadow = 0.45f;

// Floor of the border's texture level (median absolute Laplacian of L, 8-bit Lab units), so a
// perfectly flat synthetic table does not make every speck of JPEG or sensor noise "rough".
constexpr double kMinTexture = 2.0;

struct Sample {
  cv::Point point;
  Basis basis;
  std::array<float, kChannels> value;
};

// The shadow candidates that lie in rough patches: where the median absolute Laplacian of L
// over 5x5 pixels exceeds `ratio` times the image border's. A shadow darkens the table and
// keeps its texture; grey fur, grain and print are rougher. Laplacians that reach outside the
// candidates count as 0, so the outline of the object makes nothing rough, and the median
// ignores the one or two pixel rows along the rim of a shadow: both are edges, not texture.
cv::Mat roughCandidates(const cv::Mat& lab,
                        const cv::Mat& candidates,
                        const std::vector<Sample>& samples,
                        double ratio) {
  cv::Mat lightness;
  cv::extractChannel(lab, lightness, 0);
  cv::Mat laplacian;
  cv::Laplacian(lightness, laplacian, CV_32F, 1);
  cv::Mat roughness = cv::abs(laplacian);
  std::vector<float> border;
  border.reserve(samples.size());
  for (const Sample& s : samples) border.push_back(roughness.at<float>(s.point));
  const double limit = ratio * std::max(kMinTexture, median(std::move(border)));

  cv::Mat inside;
  cv::erode(candidates, inside, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  roughness.setTo(0.0, ~inside);
  cv::medianBlur(roughness, roughness, 5);
  return (roughness > limit) & candidates;
}

}  // namespace

cv::Mat backgroundDistance(const cv::Mat& lab, const cv::Mat& bgr, const DistanceWeights& weights) {
  const int rows = lab.rows;
  const int cols = lab.cols;
  const int band =
      std::max(2, static_cast<int>(std::lround(weights.border_fraction * std::min(rows, cols))));
  const double half_w = (cols - 1) / 2.0;
  const double half_h = (rows - 1) / 2.0;
  auto nx = [&](int x) { return (x - half_w) / half_w; };
  auto ny = [&](int y) { return (y - half_h) / half_h; };

  // Border samples, thinned to about two thousand so the fit costs little at any size.
  std::vector<Sample> samples;
  const long border_pixels = 2L * band * (rows + cols);
  const int step = std::max(1, static_cast<int>(border_pixels / 2000));
  int counter = 0;
  for (int y = 0; y < rows; ++y) {
    const bool row_in_band = y < band || y >= rows - band;
    for (int x = 0; x < cols; ++x) {
      if (!row_in_band && x >= band && x < cols - band) {
        x = cols - band - 1;
        continue;
      }
      if (counter++ % step != 0) continue;
      Sample sample{{x, y}, terms(nx(x), ny(y)), {}};
      const auto& l = lab.at<cv::Vec3f>(y, x);
      const auto& c = bgr.at<cv::Vec3f>(y, x);
      sample.value = {l[0], l[1], l[2], c[0], c[1], c[2]};
      samples.push_back(sample);
    }
  }

  // Least squares through the normal equations: one 6 x 6 system shared by all channels,
  // accumulated in double precision.
  std::array<Surface, kChannels> surfaces{};
  std::array<double, 3> spread{};
  std::vector<char> inlier(samples.size(), 1);
  std::array<std::vector<float>, 3> residuals;
  for (int pass = 0; pass < 2; ++pass) {
    cv::Matx<double, kTerms, kTerms> normal = cv::Matx<double, kTerms, kTerms>::zeros();
    std::array<cv::Matx<double, kTerms, 1>, kChannels> moment{};
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!inlier[i]) continue;
      const Sample& s = samples[i];
      for (std::size_t r = 0; r < kTerms; ++r) {
        const double br = static_cast<double>(s.basis[r]);
        for (std::size_t c = 0; c < kTerms; ++c) {
          normal(static_cast<int>(r), static_cast<int>(c)) += br * static_cast<double>(s.basis[c]);
        }
        for (std::size_t c = 0; c < kChannels; ++c) {
          moment[c](static_cast<int>(r)) += br * static_cast<double>(s.value[c]);
        }
      }
    }
    for (std::size_t c = 0; c < kChannels; ++c) {
      cv::Matx<double, kTerms, 1> solution;
      cv::solve(normal, moment[c], solution, cv::DECOMP_SVD);
      for (std::size_t t = 0; t < kTerms; ++t) surfaces[c][t] = solution(static_cast<int>(t));
    }
    for (std::size_t c = 0; c < 3; ++c) {
      residuals[c].assign(samples.size(), 0.0f);
      std::vector<float> kept;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        residuals[c][i] = static_cast<float>(std::fabs(static_cast<double>(samples[i].value[c]) -
                                                       evaluate(surfaces[c], samples[i].basis)));
        if (inlier[i]) kept.push_back(residuals[c][i]);
      }
      spread[c] = std::max(kMinSpread[c], 1.4826 * median(std::move(kept)));
    }
    if (pass == 1) break;
    // Drop border samples that look like something other than background, then refit.
    for (std::size_t i = 0; i < samples.size(); ++i) {
      double z2 = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const double z = static_cast<double>(residuals[c][i]) / spread[c];
        z2 += z * z;
      }
      inlier[i] = z2 < 9.0 * 3;
    }
  }

  cv::Mat distance(rows, cols, CV_32F);
  // Without the texture rule a shadow is zeroed at once; with it the shadow test's pixels are
  // collected first, since roughness needs their neighbours.
  const bool texture_rule = weights.shadow_texture > 0;
  cv::Mat candidates;
  if (texture_rule) candidates = cv::Mat::zeros(rows, cols, CV_8U);
  const float inv_l = static_cast<float>(1.0 / spread[0]);
  const float inv_a = static_cast<float>(1.0 / spread[1]);
  const float inv_b = static_cast<float>(1.0 / spread[2]);
  const float darkening = static_cast<float>(weights.darkening_weight);
  const float brightening = static_cast<float>(kBrighteningWeight);
  const float tolerance = static_cast<float>(weights.shadow_tolerance);
  const float noise = static_cast<float>(kShadowNoise);
  for (int y = 0; y < rows; ++y) {
    const auto* in = lab.ptr<cv::Vec3f>(y);
    const auto* color = bgr.ptr<cv::Vec3f>(y);
    auto* out = distance.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const Basis basis = terms(nx(x), ny(y));
      std::array<float, kChannels> model{};
      for (std::size_t c = 0; c < kChannels; ++c) {
        model[c] = static_cast<float>(evaluate(surfaces[c], basis));
      }
      const float dl = (in[x][0] - model[0]) * inv_l;
      const float da = (in[x][1] - model[1]) * inv_a;
      const float db = (in[x][2] - model[2]) * inv_b;
      const float wl = dl < 0 ? darkening : brightening;
      out[x] = std::sqrt(wl * dl * dl + da * da + db * db);
      if (dl >= 0 || out[x] == 0.0f) continue;
      // Shadow test: one darkening factor explains all three channels.
      const float sum_model = std::max(1.0f, model[3] + model[4] + model[5]);
      const float factor = (color[x][0] + color[x][1] + color[x][2]) / sum_model;
      if (factor >= 1.0f || factor < kDarkestShadow) continue;
      bool shadow = true;
      for (int c = 0; c < 3 && shadow; ++c) {
        const float expected = factor * model[3 + static_cast<std::size_t>(c)];
        shadow = std::fabs(color[x][c] - expected) <= tolerance * expected + noise;
      }
      if (!shadow) continue;
      if (texture_rule) {
        candidates.at<uchar>(y, x) = 255;
      } else {
        out[x] = 0.0f;
      }
    }
  }
  if (texture_rule) {
    candidates &= ~roughCandidates(lab, candidates, samples, weights.shadow_texture);
    distance.setTo(0.0, candidates);
  }
  return distance;
}

}  // namespace hybridcat::vision::detail
