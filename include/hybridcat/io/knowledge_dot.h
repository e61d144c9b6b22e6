#pragma once

#include <string>

#include "hybridcat/knowledge/learner.h"

namespace hybridcat::io {

/// The knowledge graph in Graphviz DOT, drawn like the paper's example graph: a node per
/// category, its feature nodes with the interval tables, the occurrence probabilities on the
/// links, its experience node; dashed edges between categories whose normalised similarity is
/// at least `min_similarity`.
std::string knowledgeDot(const knowledge::Learner& learner, double min_similarity);

}  // namespace hybridcat::io
