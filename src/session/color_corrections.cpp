#include "hybridcat/session/color_corrections.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "hybridcat/io/labels_csv.h"

namespace hybridcat::session {
namespace {

// A color a person names: one of the models' classes, or a new one for the next adaptation
// to add (docs/perception.md, P15), which must then be a name a schema can take.
Status checkColorName(const std::string& color, const std::string& source) {
  if (color.empty() || color == "unknown" || color == "other" ||
      color.find_first_of(",\" \t\r\n\v\f") != std::string::npos) {
    return Error{ErrorCode::InvalidInput,
                 source + ": '" + color +
                     "' cannot name a color (empty, 'unknown', 'other', or with ',', '\"' or "
                     "white space)"};
  }
  return Ok{};
}

}  // namespace

bool ColorCorrections::isKnownColor(const vision::Perception& perception,
                                    const std::string& color) {
  const auto& colors = perception.channels().at(0).classifier.labels();
  return std::find(colors.begin(), colors.end(), color) != colors.end();
}

Result<ColorCorrections> ColorCorrections::open(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream created(path);
    created << "file,color,shape\n";
    if (!created.flush()) return Error{ErrorCode::IoError, path.string() + ": cannot write"};
    return ColorCorrections(path);
  }
  // Whatever is in it must stay a labels file that train --adapt reads.
  auto rows = io::readLabelsCsv(path.string());
  if (!rows) return rows.error();
  return ColorCorrections(path);
}

Result<std::string> ColorCorrections::add(const cv::Mat& image,
                                          const vision::Percept& percept,
                                          const vision::Perception& perception,
                                          const std::string& color,
                                          const std::string& source) {
  if (auto known = checkColorName(color, source); !known) return known.error();
  // The object's box in the picture's pixels, with half its size of table on every side: the
  // background model of the adaptation's segmentation needs a border of table.
  const vision::Segmentation& s = percept.segmentation;
  const double k = 1.0 / s.scale;
  const cv::Rect box(cvRound(s.box.x * k), cvRound(s.box.y * k), cvRound(s.box.width * k),
                     cvRound(s.box.height * k));
  const int margin_x = box.width / 2;
  const int margin_y = box.height / 2;
  const cv::Rect crop = cv::Rect(box.x - margin_x, box.y - margin_y, box.width + 2 * margin_x,
                                 box.height + 2 * margin_y) &
                        cv::Rect(0, 0, image.cols, image.rows);
  const auto& shapes = perception.channels().at(1).classifier.labels();
  const auto& p = percept.percentages.at(1);
  const std::string shape = shapes.at(
      static_cast<std::size_t>(std::distance(p.begin(), std::max_element(p.begin(), p.end()))));
  // A name not taken yet beside the labels file.
  const std::filesystem::path directory = path_.has_parent_path() ? path_.parent_path() : ".";
  std::filesystem::path picture;
  for (int n = 1;; ++n) {
    picture = directory / ("corrected_" + std::to_string(n) + ".png");
    if (!std::filesystem::exists(picture)) break;
  }
  if (!cv::imwrite(picture.string(), image(crop))) {
    return Error{ErrorCode::IoError, picture.string() + ": cannot write"};
  }
  std::ofstream labels(path_, std::ios::app);
  labels << picture.filename().string() << ',' << color << ',' << shape << '\n';
  if (!labels.flush()) return Error{ErrorCode::IoError, path_.string() + ": cannot write"};
  return picture.string();
}

Status ColorCorrections::relabel(const std::string& picture,
                                 const std::string& color,
                                 const std::string& source) {
  if (auto known = checkColorName(color, source); !known) return known;
  const std::string file = std::filesystem::path(picture).filename().string();
  std::ifstream in(path_);
  std::vector<std::string> lines;
  bool found = false;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name, old_color, shape;
    if (!lines.empty() && std::getline(fields, name, ',') && name == file &&
        std::getline(fields, old_color, ',') && std::getline(fields, shape)) {
      line = name + ',' + color + ',' + shape;
      found = true;
    }
    lines.push_back(line);
  }
  if (!found) {
    return Error{ErrorCode::InvalidInput, path_.string() + ": holds no row for " + file};
  }
  // Written beside it and renamed over it: a crash leaves the old file or the new, whole.
  const std::filesystem::path written = path_.string() + ".new";
  {
    std::ofstream out(written, std::ios::trunc);
    for (const std::string& line : lines) out << line << '\n';
    if (!out.flush()) return Error{ErrorCode::IoError, written.string() + ": cannot write"};
  }
  std::error_code ec;
  std::filesystem::rename(written, path_, ec);
  if (ec) return Error{ErrorCode::IoError, path_.string() + ": cannot replace: " + ec.message()};
  return Ok{};
}

}  // namespace hybridcat::session
