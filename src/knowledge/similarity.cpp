#include "hybridcat/knowledge/similarity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hybridcat::knowledge {
namespace {

// One direction of equation 2: every vector of `from` is matched with its best partner in `to`.
double directedSimilarity(const std::vector<IntervalVector>& from,
                          double objects_from,
                          const std::vector<IntervalVector>& to,
                          double objects_to,
                          FeatureSimilarity reading) {
  const bool weigh_partner = reading == FeatureSimilarity::Paper;
  double sum = 0.0;
  for (const IntervalVector& cj : from) {
    const double pj = static_cast<double>(cj.count) / objects_from;
    double best = -std::numeric_limits<double>::infinity();
    for (const IntervalVector& ck : to) {
      const double pk = weigh_partner ? static_cast<double>(ck.count) / objects_to : 1.0;
      best = std::max(best, (1.0 - intervalDistance(cj.bounds, ck.bounds)) * pj * pk);
    }
    sum += best;
  }
  return sum;
}

// The mean distance between two members' vectors, over 2: 0 for a category whose members share
// one vector, 1 - 1/n for n equally likely vectors as far apart as percentages can be.
double spread(const std::vector<IntervalVector>& vectors, double objects) {
  double sum = 0.0;
  for (std::size_t j = 0; j < vectors.size(); ++j) {
    for (std::size_t k = j + 1; k < vectors.size(); ++k) {
      sum += static_cast<double>(vectors[j].count) * static_cast<double>(vectors[k].count) *
             intervalDistance(vectors[j].bounds, vectors[k].bounds);
    }
  }
  return sum / (objects * objects);
}

double nearest(const std::vector<IntervalVector>& a,
               double na,
               const std::vector<IntervalVector>& b,
               double nb,
               FeatureSimilarity reading) {
  if (a.size() < b.size()) return directedSimilarity(a, na, b, nb, reading);
  if (b.size() < a.size()) return directedSimilarity(b, nb, a, na, reading);
  return 0.5 *
         (directedSimilarity(a, na, b, nb, reading) + directedSimilarity(b, nb, a, na, reading));
}

}  // namespace

double featureSimilarity(const std::vector<IntervalVector>& a,
                         std::int64_t objects_a,
                         const std::vector<IntervalVector>& b,
                         std::int64_t objects_b,
                         FeatureSimilarity reading) {
  if (a.empty() || b.empty()) return 0.0;
  if (reading != FeatureSimilarity::Expected && a.size() == 1 && b.size() == 1 &&
      a[0].count == objects_a && b[0].count == objects_b) {
    // One vector each, holding every object: P(c) = 1 on both sides, and the nearest-partner
    // readings give 1 - Delta, to the last bit, at half the cost of the general path below.
    return 1.0 - intervalDistance(a[0].bounds, b[0].bounds);
  }
  const auto na = static_cast<double>(objects_a);
  const auto nb = static_cast<double>(objects_b);
  if (reading == FeatureSimilarity::Expected) {
    // Summed in both orders and averaged, so that (a, b) and (b, a) agree to the last bit.
    auto pairs = [](const std::vector<IntervalVector>& x, const std::vector<IntervalVector>& y) {
      double sum = 0.0;
      for (const IntervalVector& cj : x) {
        for (const IntervalVector& ck : y) {
          sum += (1.0 - intervalDistance(cj.bounds, ck.bounds)) * static_cast<double>(cj.count) *
                 static_cast<double>(ck.count);
        }
      }
      return sum;
    };
    return 0.5 * (pairs(a, b) + pairs(b, a)) / (na * nb);
  }
  if (reading == FeatureSimilarity::NearestSpread) {
    // Symmetric to the last bit: the product of the two discounts does not depend on the order.
    const double discount = std::sqrt((1.0 - spread(a, na)) * (1.0 - spread(b, nb)));
    return nearest(a, na, b, nb, FeatureSimilarity::ExpectedNearest) * discount;
  }
  return nearest(a, na, b, nb, reading);
}

double experienceSimilarity(std::span<const Experience> a,
                            std::span<const Experience> b,
                            SharedNegative shared_negative,
                            DistinctPositives distinct_positives) {
  const bool a_has_positive = std::find(a.begin(), a.end(), Experience::Positive) != a.end();
  const bool b_has_positive = std::find(b.begin(), b.end(), Experience::Positive) != b.end();
  double sum = 0.0;
  int evidence = 0;
  for (std::size_t action = 0; action < a.size(); ++action) {
    const Experience ea = a[action];
    const Experience eb = b[action];
    if (ea == Experience::None || eb == Experience::None) {
      const bool positive_vs_untried = (ea == Experience::Positive && b_has_positive) ||
                                       (eb == Experience::Positive && a_has_positive);
      if (distinct_positives == DistinctPositives::Disagreement && positive_vs_untried) {
        sum -= 1.0;
        ++evidence;
      }
      continue;
    }
    if (ea == Experience::Neutral || eb == Experience::Neutral) {
      ++evidence;  // tried by both, but a neutral reward says neither yes nor no
    } else if (ea != eb) {
      sum -= 1.0;
      ++evidence;
    } else if (ea == Experience::Positive || shared_negative == SharedNegative::Agreement) {
      sum += 1.0;
      ++evidence;
    }
  }
  return evidence == 0 ? 0.0 : sum / evidence;
}

}  // namespace hybridcat::knowledge
