#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace hybridcat::knowledge::detail {

/// Per-attribute similarities of every pair of category slots (attributes: the features, then
/// experience). Weights are global and change often, so the unweighted values are kept and
/// combined with the current weights on demand; only the rows of changed categories are
/// recomputed. Capacity grows by doubling, so a step that creates no category allocates
/// nothing here.
class SimilarityCache {
 public:
  explicit SimilarityCache(std::size_t attributes) : attributes_(attributes) {}

  std::size_t capacity() const { return capacity_; }

  /// Makes room for slots [0, slots); keeps the values of existing slots.
  void reserve(std::size_t slots) {
    if (slots <= capacity_) return;
    std::size_t capacity = std::max<std::size_t>(capacity_ * 2, 16);
    while (capacity < slots) capacity *= 2;
    std::vector<double> grown(capacity * capacity * attributes_, 0.0);
    for (std::size_t s = 0; s < capacity_; ++s) {
      std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(index(s, 0)),
                  capacity_ * attributes_,
                  grown.begin() + static_cast<std::ptrdiff_t>(s * capacity * attributes_));
    }
    values_ = std::move(grown);
    capacity_ = capacity;
  }

  std::span<double> at(std::size_t s, std::size_t t) {
    return {values_.data() + index(s, t), attributes_};
  }
  std::span<const double> at(std::size_t s, std::size_t t) const {
    return {values_.data() + index(s, t), attributes_};
  }

 private:
  std::size_t index(std::size_t s, std::size_t t) const {
    return (s * capacity_ + t) * attributes_;
  }

  std::size_t attributes_;
  std::size_t capacity_ = 0;
  std::vector<double> values_;
};

}  // namespace hybridcat::knowledge::detail
