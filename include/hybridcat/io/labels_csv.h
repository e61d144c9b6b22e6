#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hybridcat/core/result.h"

namespace hybridcat::io {

/// One row of a labels file: an image path (relative paths are taken from the labels file's
/// directory) and its true color and shape.
struct LabelRow {
  std::string file;
  std::string color;
  std::string shape;
  std::string mask;  ///< optional column "mask": the true mask's image file
  /// Optional column "group": pictures of one physical object share it, so cross-validation
  /// never trains on one picture of an object and tests on another. Empty: the row is a
  /// group of its own.
  std::string group;
};

/// Reads a CSV labels file whose header names at least `file`, `color` and `shape`; other
/// columns are ignored. Errors name the line.
Result<std::vector<LabelRow>> readLabelsCsv(const std::string& path);

/// The physical object of every row, numbered from 0 in order of first appearance: rows that
/// share a group are one object, a row without a group is an object of its own.
std::vector<std::size_t> objectOfRows(const std::vector<LabelRow>& rows);

}  // namespace hybridcat::io
