#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/interval.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::knowledge {

/// Equation 2: the similarity of two categories regarding one feature,
///   sum over c_j in C_j of max over c_k in C_k of (1 - Delta(c_j, c_k)) * P(c_j) * P(c_k),
/// where C_j is the smaller of the two sets of interval vectors. With sets of equal size the
/// two directions can differ, so their mean is taken, which keeps the measure symmetric.
/// `objects_*` are the categories' object counts (for P). In [-1, 1] for percentage vectors.
/// FeatureSimilarity::ExpectedNearest drops P(c_k) from the product (docs/algorithm.md D30), and
/// NearestSpread discounts that by how much each category's members differ (D42).
double featureSimilarity(const std::vector<IntervalVector>& a,
                         std::int64_t objects_a,
                         const std::vector<IntervalVector>& b,
                         std::int64_t objects_b,
                         FeatureSimilarity reading = FeatureSimilarity::Paper);

/// sigma_e, the similarity regarding experience: the mean over the pieces of evidence of +1
/// (agreement) and -1 (disagreement), 0 without evidence. Evidence is every action both have
/// tried (same reward +1, positive against negative -1, neutral against anything 0; two
/// negatives as `shared_negative` says) and, with DistinctPositives::Disagreement, every action
/// one category found positive while the other, untried on it, is positive elsewhere (-1).
double experienceSimilarity(std::span<const Experience> a,
                            std::span<const Experience> b,
                            SharedNegative shared_negative,
                            DistinctPositives distinct_positives);

}  // namespace hybridcat::knowledge
