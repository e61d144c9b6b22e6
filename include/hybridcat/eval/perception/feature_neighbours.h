#pragma once

#include <cstddef>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/eval/perception/evaluation.h"
#include "hybridcat/io/labels_csv.h"

namespace hybridcat::eval::perception {

/// The paper's features without its networks: every picture of a labeled set is called what
/// most of its k nearest pictures of other objects are labeled, nearest by the Euclidean
/// distance between the classifier inputs of one feature channel (OpenCV's ml::KNearest; a tie
/// goes to the class listed first). Pictures of the same object (io::LabelRow::group) are never
/// each other's neighbours, and only pictures of a known class are neighbours. It trains
/// nothing and renders nothing, so it measures how well the features themselves separate the
/// labels: where it does no better than the networks, the pictures they misread lie among
/// pictures of another class in what the networks see.
///
/// `perceived` is evaluatePerception() of labeledFiles(rows), its answers in the rows' order.
/// A picture without an answer stays without one. Errors: k is 0, or the answers and rows
/// differ in number.
Result<PerceptionEvaluation> classifyByNeighbours(const PerceptionEvaluation& perceived,
                                                  const std::vector<io::LabelRow>& rows,
                                                  std::size_t k);

}  // namespace hybridcat::eval::perception
