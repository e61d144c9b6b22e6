#include "color_corrections.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "hybridcat/io/labels_csv.h"

namespace hybridcat::cli {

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
  const auto& colors = perception.channels().at(0).classifier.labels();
  if (std::find(colors.begin(), colors.end(), color) == colors.end()) {
    std::string known;
    for (const std::string& name : colors) known += (known.empty() ? "" : ", ") + name;
    return Error{ErrorCode::InvalidInput,
                 source + ": '" + color + "' is not a color the models know (" + known + ")"};
  }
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

}  // namespace hybridcat::cli
