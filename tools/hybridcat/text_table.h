#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace hybridcat::cli {

/// A plain-text table: a header row and aligned columns, numbers right-aligned.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A share as a table cell: "0.945 (4305/4555)", or "-" when `whole` is 0.
std::string shareCell(std::size_t part, std::size_t whole);

}  // namespace hybridcat::cli
