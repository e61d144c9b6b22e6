#include "hybridcat/io/labels_csv.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>

namespace hybridcat::io {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

}  // namespace

Result<std::vector<LabelRow>> readLabelsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::IoError, path + ": cannot open the labels file"};
  std::string line;
  std::size_t number = 0;
  bool has_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] != '#') {
      has_header = true;
      break;
    }
  }
  if (!has_header) return Error{ErrorCode::ParseError, path + ": the file is empty"};
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    return std::nullopt;
  };
  const auto file = column("file");
  const auto color = column("color");
  const auto shape = column("shape");
  const auto mask = column("mask");
  const auto group = column("group");
  const auto placement = column("placement");
  if (!file || !color || !shape) {
    return Error{ErrorCode::ParseError,
                 path + ":" + std::to_string(number) +
                     ": the header must name the columns file, color and shape"};
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<LabelRow> rows;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const std::vector<std::string> fields = splitCsv(line);
    const std::size_t needed = std::max({*file, *color, *shape}) + 1;
    if (fields.size() < needed) {
      return Error{ErrorCode::ParseError, path + ":" + std::to_string(number) + ": expected " +
                                              std::to_string(header.size()) + " fields, got " +
                                              std::to_string(fields.size())};
    }
    LabelRow row;
    const std::filesystem::path image(fields[*file]);
    row.file = (image.is_absolute() ? image : base / image).string();
    row.color = fields[*color];
    row.shape = fields[*shape];
    if (mask && *mask < fields.size() && !fields[*mask].empty()) {
      const std::filesystem::path mask_file(fields[*mask]);
      row.mask = (mask_file.is_absolute() ? mask_file : base / mask_file).string();
    }
    if (group && *group < fields.size()) row.group = fields[*group];
    if (placement && *placement < fields.size()) row.placement = fields[*placement];
    rows.push_back(std::move(row));
  }
  return rows;
}

Status writeRenderedLabelsCsv(std::ostream& out,
                              const std::vector<RenderedLabelRow>& rows,
                              bool with_masks,
                              const Provenance& provenance,
                              const std::string& name) {
  const bool with_placement =
      std::any_of(rows.begin(), rows.end(), [](const auto& row) { return !row.placement.empty(); });
  out << provenanceComment(provenance) << '\n'
      << "file,color,shape,object,color_range,background,elongated" << (with_masks ? ",mask" : "")
      << (with_placement ? ",placement" : "") << '\n';
  for (const RenderedLabelRow& row : rows) {
    out << row.label.file << ',' << row.label.color << ',' << row.label.shape << ',' << row.object
        << ',' << row.color_range << ',' << row.background << ',' << (row.elongated ? 1 : 0);
    if (with_masks) out << ',' << row.label.mask;
    if (with_placement) out << ',' << row.placement;
    out << '\n';
  }
  if (!out.flush()) return Error{ErrorCode::IoError, name + ": cannot write"};
  return Ok{};
}

std::vector<std::size_t> objectOfRows(const std::vector<LabelRow>& rows) {
  std::vector<std::size_t> object_of_row;
  std::map<std::string, std::size_t> named;
  std::size_t objects = 0;
  for (const LabelRow& row : rows) {
    if (row.group.empty()) {
      object_of_row.push_back(objects++);
      continue;
    }
    auto [found, added] = named.try_emplace(row.group, objects);
    if (added) ++objects;
    object_of_row.push_back(found->second);
  }
  return object_of_row;
}

}  // namespace hybridcat::io
