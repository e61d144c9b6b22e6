#pragma once

#include <filesystem>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::session {

/// The pictures whose color a person corrected (`color NAME` before the reward in `hybridcat
/// session`, "The color is really" in the page of `hybridcat serve`), kept as a labels file
/// (file,color,shape) for the next `hybridcat train --adapt --photos`: each object is cut out
/// of its picture with a margin of table around it, written as a PNG beside the labels file,
/// and given a row with the color the person named and the shape perception saw.
class ColorCorrections {
 public:
  /// Opens `path` for appending, creating it with its header when missing; an existing file
  /// must be a labels file (its header names file, color and shape).
  static Result<ColorCorrections> open(const std::filesystem::path& path);

  /// Keeps the object `percept` found in `image` as of color `color`; `source` names the
  /// picture in messages. Returns the path of the picture written. A color the models do not
  /// know is kept too: the next `train --adapt` adds it as a class (docs/perception.md, P15);
  /// "unknown", "other" and names with ',', '"' or white space are refused.
  Result<std::string> add(const cv::Mat& image,
                          const vision::Percept& percept,
                          const vision::Perception& perception,
                          const std::string& color,
                          const std::string& source);

  /// Gives the picture `picture` (as add() returned it) the color `color` instead: a person who
  /// picked the wrong name corrects the correction, and the picture keeps one row.
  Status relabel(const std::string& picture, const std::string& color, const std::string& source);

  const std::filesystem::path& path() const { return path_; }

  /// Whether `color` is one of the classes of `perception`'s color model.
  static bool isKnownColor(const vision::Perception& perception, const std::string& color);

 private:
  explicit ColorCorrections(std::filesystem::path path) : path_(std::move(path)) {}

  std::filesystem::path path_;
};

}  // namespace hybridcat::session
