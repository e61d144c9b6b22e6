#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "hybridcat/knowledge/learner.h"

namespace hybridcat::io {

/// A category forgotten because it was unseen for too long (LearnerOptions::decay): its id, the
/// objects it held, and the step it faded at (an Event::Kind::Faded of the episode log).
struct FadedCategory {
  knowledge::CategoryId id = knowledge::kNoCategory;
  std::int64_t objects = 0;
  std::uint64_t step = 0;
};

/// The knowledge graph in Graphviz DOT, drawn like the paper's example graph: a node per
/// category, its feature nodes with the interval tables, the occurrence probabilities on the
/// links, its experience node; dashed edges between categories whose normalised similarity is
/// at least `min_similarity`. Categories that faded (oldest first) are drawn apart, dashed, the
/// latest kFadedDrawn of them, with how many there were in all. A `title` (the task of a file
/// that holds several) is written above the graph.
std::string knowledgeDot(const knowledge::Learner& learner,
                         double min_similarity,
                         std::span<const FadedCategory> faded = {},
                         const std::string& title = {});
inline constexpr std::size_t kFadedDrawn = 12;

}  // namespace hybridcat::io
