#include "hybridcat/eval/perception/confusion_matrix.h"

#include <limits>
#include <stdexcept>

namespace hybridcat::eval::perception {

ConfusionMatrix::ConfusionMatrix(std::vector<std::string> classes)
    : classes_(std::move(classes)),
      counts_(classes_.size(), std::vector<std::size_t>(classes_.size() + 1, 0)) {}

void ConfusionMatrix::add(std::string_view truth, std::optional<std::size_t> predicted) {
  const std::size_t column = predicted.value_or(classes_.size());
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    if (classes_[c] == truth) {
      ++counts_[c][column];
      return;
    }
  }
  auto& row = unknown_[std::string(truth)];
  if (row.empty()) row.assign(classes_.size() + 1, 0);
  ++row[column];
}

void ConfusionMatrix::merge(const ConfusionMatrix& other) {
  if (other.classes_ != classes_) {
    throw std::invalid_argument("ConfusionMatrix::merge: the matrices have different classes");
  }
  for (std::size_t c = 0; c < counts_.size(); ++c) {
    for (std::size_t a = 0; a < counts_[c].size(); ++a) counts_[c][a] += other.counts_[c][a];
  }
  for (const auto& [truth, row] : other.unknown_) {
    auto& mine = unknown_[truth];
    if (mine.empty()) mine.assign(row.size(), 0);
    for (std::size_t a = 0; a < row.size(); ++a) mine[a] += row[a];
  }
}

std::size_t ConfusionMatrix::support(std::size_t c) const {
  std::size_t sum = 0;
  for (std::size_t n : counts_.at(c)) sum += n;
  return sum;
}

std::size_t ConfusionMatrix::answered(std::size_t c) const {
  std::size_t sum = 0;
  for (const auto& row : counts_) sum += row.at(c);
  return sum;
}

double ConfusionMatrix::recall(std::size_t c) const {
  const std::size_t n = support(c);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(counts_[c][c]) / static_cast<double>(n);
}

double ConfusionMatrix::precision(std::size_t c) const {
  const std::size_t n = answered(c);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(counts_[c][c]) / static_cast<double>(n);
}

std::size_t ConfusionMatrix::total() const {
  std::size_t sum = 0;
  for (std::size_t c = 0; c < classes_.size(); ++c) sum += support(c);
  return sum;
}

double ConfusionMatrix::accuracy() const {
  const std::size_t n = total();
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  std::size_t correct = 0;
  for (std::size_t c = 0; c < classes_.size(); ++c) correct += counts_[c][c];
  return static_cast<double>(correct) / static_cast<double>(n);
}

}  // namespace hybridcat::eval::perception
