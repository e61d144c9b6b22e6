#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hybridcat::eval::perception {

/// Counts of true class against classifier answer (paper: "Feature extraction", its tables of
/// P(Y = c | X = c) and P(X = c | Y = c)). An image perception could not answer counts in the
/// extra "none" column of its true class, so recall includes the failures.
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(std::vector<std::string> classes = {});

  /// Records one object whose true label is `truth` and whose answer is class index
  /// `predicted`, or no answer (std::nullopt). A truth outside classes() is kept on its own
  /// row in unknown(): what the classifier says about objects it does not know.
  void add(std::string_view truth, std::optional<std::size_t> predicted);
  /// Adds the counts of `other`, which must have the same classes (std::invalid_argument).
  void merge(const ConfusionMatrix& other);

  const std::vector<std::string>& classes() const { return classes_; }
  /// counts()[truth][answer], answer classes().size() being "none".
  const std::vector<std::vector<std::size_t>>& counts() const { return counts_; }
  const std::map<std::string, std::vector<std::size_t>>& unknown() const { return unknown_; }

  /// Objects whose true class is c.
  std::size_t support(std::size_t c) const;
  /// Objects the classifier called c (known truths only).
  std::size_t answered(std::size_t c) const;
  /// P(Y = c | X = c): of the objects of class c, the share called c. NaN without support.
  double recall(std::size_t c) const;
  /// P(X = c | Y = c): of the objects called c, the share that are c. NaN if none was.
  double precision(std::size_t c) const;
  /// Share of known-class objects classified correctly.
  double accuracy() const;
  std::size_t total() const;

 private:
  std::vector<std::string> classes_;
  std::vector<std::vector<std::size_t>> counts_;
  std::map<std::string, std::vector<std::size_t>> unknown_;
};

}  // namespace hybridcat::eval::perception
