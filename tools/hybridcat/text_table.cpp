#include "text_table.h"

#include <algorithm>
#include <cctype>
#include <ostream>

#include "hybridcat/core/format.h"

namespace hybridcat::cli {
namespace {

bool looksNumeric(const std::string& cell) {
  if (cell.empty()) return false;
  return std::all_of(cell.begin(), cell.end(), [](unsigned char c) {
    return std::isdigit(c) || c == '.' || c == '-' || c == '%' || c == '+';
  });
}

}  // namespace

std::string shareCell(std::size_t part, std::size_t whole) {
  if (whole == 0) return "-";
  return formatNumber(static_cast<double>(part) / static_cast<double>(whole), 3) + " (" +
         std::to_string(part) + "/" + std::to_string(whole) + ")";
}

void TextTable::print(std::ostream& out) const {
  std::vector<std::size_t> widths(header_.size(), 0);
  auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c) {
      widths[c] = std::max(widths[c], row[c].size());
    }
  };
  measure(header_);
  for (const auto& row : rows_) measure(row);
  auto printRow = [&](const std::vector<std::string>& row) {
    std::string line;
    for (std::size_t c = 0; c < widths.size(); ++c) {
      const std::string cell = c < row.size() ? row[c] : "";
      const std::string pad(widths[c] - cell.size(), ' ');
      const bool last = c + 1 == widths.size();
      if (c > 0) line += "  ";
      if (looksNumeric(cell) && c > 0) {
        line += pad + cell;
      } else {
        line += cell + (last ? "" : pad);
      }
    }
    out << line << '\n';
  };
  printRow(header_);
  std::vector<std::string> rule;
  for (std::size_t w : widths) rule.emplace_back(w, '-');
  printRow(rule);
  for (const auto& row : rows_) printRow(row);
}

}  // namespace hybridcat::cli
