// widenState(): a learner's knowledge carried over to a schema with more characteristics.

#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::knowledge {

std::vector<double> widenValues(std::span<const double> values,
                                std::span<const std::size_t> positions,
                                std::size_t wider_count) {
  std::vector<double> wide(wider_count, 0.0);
  for (std::size_t i = 0; i < values.size() && i < positions.size(); ++i)
    wide[positions[i]] = values[i];
  return wide;
}

Result<LearnerState> widenState(const LearnerState& state, const Schema& wider) {
  auto positions = state.schema.positionsIn(wider);
  if (!positions) return positions.error();
  LearnerState wide = state;
  wide.schema = wider;
  for (Category& category : wide.categories) {
    for (std::size_t f = 0; f < category.features.size(); ++f) {
      const std::size_t from = state.schema.offset(f);
      const std::size_t to = wider.offset(f);
      for (IntervalVector& vector : category.features[f]) {
        std::vector<Interval> bounds(wider.width(f), Interval{0.0, 0.0});
        for (std::size_t c = 0; c < vector.bounds.size(); ++c)
          bounds[(*positions)[from + c] - to] = vector.bounds[c];
        vector.bounds = std::move(bounds);
      }
    }
  }
  return wide;
}

}  // namespace hybridcat::knowledge
