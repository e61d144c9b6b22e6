#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "hybridcat/core/provenance.h"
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
  /// Optional column "placement" of a table's object (`apart`, `touching`, `occluding`, as
  /// `hybridcat render --max-objects` writes it); empty when the file has none.
  std::string placement;
};

/// Reads a CSV labels file whose header names at least `file`, `color` and `shape`; other
/// columns are ignored, and so are lines that start with '#' (the provenance line of a file
/// `hybridcat render` wrote). Errors name the line.
Result<std::vector<LabelRow>> readLabelsCsv(const std::string& path);

/// A rendered picture's row: its labels and what the render drew.
struct RenderedLabelRow {
  LabelRow label;      ///< file (relative to the labels file), color, shape and mask (or empty)
  std::string object;  ///< apple, ball, block, box
  std::string color_range;  ///< the palette entry its surface color was drawn from
  std::string background;
  bool elongated = false;
  /// In a picture of several objects: how it lies against the others (apart, touching,
  /// occluding); the rows of one picture share its file and each has its own mask.
  std::string placement;
};

/// Writes the labels file of rendered pictures (`hybridcat render`): the provenance as a '#'
/// line, the header file,color,shape,object,color_range,background,elongated (and mask when
/// `with_masks`, placement when a row has one), then a row per picture (per object of a
/// picture of several). A failed write is an IoError naming `name`.
Status writeRenderedLabelsCsv(std::ostream& out,
                              const std::vector<RenderedLabelRow>& rows,
                              bool with_masks,
                              const Provenance& provenance,
                              const std::string& name);

/// The physical object of every row, numbered from 0 in order of first appearance: rows that
/// share a group are one object, a row without a group is an object of its own.
std::vector<std::size_t> objectOfRows(const std::vector<LabelRow>& rows);

}  // namespace hybridcat::io
