#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hybridcat::knowledge::detail {

/// Per-attribute similarities (the features, then experience) of a bounded number of category
/// slots to every other slot: one row per cached slot. Weights are global and change often,
/// so the unweighted values are kept and combined with the current weights on demand. Each pair
/// may also keep a number of derived values (the hypotheses' kernels of D46); a row holds every
/// pair's similarities first and their derived values after them, so that the scans that read
/// only the similarities (the most similar category, the votes) read memory no wider than they
/// need.
///
/// A step reads the rows of the few categories it touches. While every row fits in
/// `budget_bytes`, every row is kept and none is computed twice, as with a matrix of every
/// pair; beyond that the cache holds as many rows as fit (at least kMinRows), the least
/// recently used giving way, so memory stays bounded where the matrix would grow with the
/// square of the categories (8 GiB at 10,000). The owner fills a row it is given; the cache
/// only keeps them.
class SimilarityCache {
 public:
  static constexpr std::size_t kMinRows = 64;

  SimilarityCache(std::size_t attributes, std::size_t derived, std::size_t budget_bytes)
      : attributes_(attributes), derived_(derived), budget_bytes_(budget_bytes) {}
  // A copy's rows are its own: the row find() gave last is the original's, so it is forgotten.
  SimilarityCache(const SimilarityCache& other)
      : attributes_(other.attributes_),
        derived_(other.derived_),
        budget_bytes_(other.budget_bytes_),
        max_rows_(other.max_rows_),
        capacity_(other.capacity_),
        clock_(other.clock_),
        rows_(other.rows_),
        row_of_slot_(other.row_of_slot_),
        spare_(other.spare_) {}
  SimilarityCache& operator=(const SimilarityCache& other) {
    if (this != &other) *this = SimilarityCache(other);
    return *this;
  }
  SimilarityCache(SimilarityCache&&) noexcept = default;
  SimilarityCache& operator=(SimilarityCache&&) noexcept = default;
  ~SimilarityCache() = default;

  std::size_t attributes() const { return attributes_; }
  std::size_t derived() const { return derived_; }
  /// Where a row keeps the similarities of its slot to slot t.
  double* values(double* row, std::size_t t) const { return row + t * attributes_; }
  /// Where a row keeps the derived values of its slot and slot t.
  double* derived(double* row, std::size_t t) const {
    return row + capacity_ * attributes_ + t * derived_;
  }

  /// Makes room for slots [0, slots) in every row; keeps the values of existing slots.
  /// Capacity grows by doubling, so a step that creates no category allocates nothing here.
  void reserve(std::size_t slots) {
    if (slots <= capacity_) return;
    std::size_t capacity = std::max<std::size_t>(capacity_ * 2, 16);
    while (capacity < slots) capacity *= 2;
    const std::size_t old_capacity = capacity_;
    capacity_ = capacity;
    max_rows_ = std::max(kMinRows, budget_bytes_ / (capacity_ * pairWidth() * sizeof(double)));
    row_of_slot_.resize(capacity_, kNone);
    last_slot_ = kNoOwner;
    if (rows_.size() > max_rows_) {
      // Fewer, longer rows fit now; they are computed again as they are read.
      rows_.clear();
      spare_.clear();
      std::fill(row_of_slot_.begin(), row_of_slot_.end(), kNone);
      return;
    }
    for (Row& row : rows_) {
      row.values.resize(capacity_ * pairWidth(), 0.0);
      // The derived values move up behind the longer run of similarities.
      const auto from =
          row.values.begin() + static_cast<std::ptrdiff_t>(old_capacity * attributes_);
      const auto count = static_cast<std::ptrdiff_t>(old_capacity * derived_);
      const auto to = row.values.begin() + static_cast<std::ptrdiff_t>(capacity_ * attributes_);
      std::copy_backward(from, from + count, to + count);
      std::fill(from, to, 0.0);  // the new slots' similarities, as a new row has them
    }
  }

  /// The row of `slot`, or nullptr when it is not cached.
  double* find(std::size_t slot) {
    // Steps read one row many times in a row.
    if (slot == last_slot_) return last_row_;
    const std::uint32_t r = slot < row_of_slot_.size() ? row_of_slot_[slot] : kNone;
    if (r == kNone) return nullptr;
    rows_[r].last_used = ++clock_;
    last_slot_ = slot;
    last_row_ = rows_[r].values.data();
    return last_row_;
  }

  /// A row for `slot`, whose values the caller must fill: a row given up earlier, else a new
  /// one, and in a full cache the least recently used.
  double* claim(std::size_t slot) {
    std::uint32_t r = kNone;
    if (!spare_.empty()) {
      r = spare_.back();
      spare_.pop_back();
    } else if (rows_.size() < max_rows_) {
      r = static_cast<std::uint32_t>(rows_.size());
      rows_.push_back({std::vector<double>(capacity_ * pairWidth(), 0.0), 0, 0});
    } else {
      r = 0;  // no spare row: every row has an owner
      for (std::uint32_t i = 1; i < rows_.size(); ++i) {
        if (rows_[i].last_used < rows_[r].last_used) r = i;
      }
      row_of_slot_[rows_[r].owner] = kNone;
      if (rows_[r].owner == last_slot_) last_slot_ = kNoOwner;
    }
    rows_[r].owner = slot;
    rows_[r].last_used = ++clock_;
    row_of_slot_[slot] = r;
    return rows_[r].values.data();
  }

  /// Forgets the row of `slot` (its category is gone); the storage is kept for the next claim,
  /// so that steps which remove and create categories allocate nothing here.
  void drop(std::size_t slot) {
    if (slot >= row_of_slot_.size() || row_of_slot_[slot] == kNone) return;
    const std::uint32_t r = row_of_slot_[slot];
    row_of_slot_[slot] = kNone;
    rows_[r].owner = kNoOwner;
    spare_.push_back(r);
    if (slot == last_slot_) last_slot_ = kNoOwner;
  }

  /// Calls f(owner slot, row) for every cached row.
  template <typename F>
  void forEachRow(F f) {
    for (Row& row : rows_) {
      if (row.owner != kNoOwner) f(row.owner, row.values.data());
    }
  }

 private:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;
  static constexpr std::size_t kNoOwner = static_cast<std::size_t>(-1);
  std::size_t pairWidth() const { return attributes_ + derived_; }

  struct Row {
    std::vector<double> values;  // capacity_ x attributes_, then capacity_ x derived_
    std::size_t owner;
    std::uint64_t last_used;
  };

  std::size_t attributes_;
  std::size_t derived_;
  std::size_t budget_bytes_;
  std::size_t max_rows_ = kMinRows;
  std::size_t capacity_ = 0;
  std::uint64_t clock_ = 0;
  std::vector<Row> rows_;
  std::vector<std::uint32_t> row_of_slot_;
  std::vector<std::uint32_t> spare_;  // rows whose slot is gone
  std::size_t last_slot_ = kNoOwner;  // the row find() gave last
  double* last_row_ = nullptr;
};

}  // namespace hybridcat::knowledge::detail
