#include "hybridcat/session/object_source.h"

#include <algorithm>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <thread>

#include "hybridcat/core/content_hash.h"
#include "hybridcat/vision/image_input.h"

namespace hybridcat::session {
namespace {

// A picture file's item: its source names the path and the bytes' content hash, so that the
// log says which photograph an episode saw even after the file was renamed or replaced.
SourceItem imageItem(const std::string& path) {
  SourceItem item;
  item.kind = SourceItem::Kind::Image;
  item.source = path;
  auto bytes = vision::readEncodedImage(path);
  if (!bytes) {
    item.image = bytes.error();
    return item;
  }
  item.source += " (" + contentHash(*bytes) + ")";
  item.image = vision::decodeColorImage(*bytes, path);
  return item;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

StreamSource::StreamSource(ObjectStream stream, std::string name)
    : stream_(std::move(stream)), name_(std::move(name)) {}

Result<std::optional<SourceItem>> StreamSource::next() {
  if (index_ >= stream_.items.size()) return std::optional<SourceItem>();
  const StreamItem& object = stream_.items[index_++];
  SourceItem item;
  item.source = name_ + ":" + std::to_string(index_) + (object.type.empty() ? "" : " ");
  item.source.append(object.type);
  item.values = object.values;
  item.correct_action = object.correct_action;
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(name_, ec);
  item.request_id = "stream:" + (ec ? name_ : absolute.lexically_normal().string()) + ":" +
                    std::to_string(index_);
  return std::optional<SourceItem>(std::move(item));
}

ImageFilesSource::ImageFilesSource(std::vector<std::string> paths) : paths_(std::move(paths)) {}

Result<std::optional<SourceItem>> ImageFilesSource::next() {
  if (index_ >= paths_.size()) return std::optional<SourceItem>();
  return std::optional<SourceItem>(imageItem(paths_[index_++]));
}

WatchedFolderSource::WatchedFolderSource(std::filesystem::path folder,
                                         std::chrono::duration<double> poll)
    : folder_(std::move(folder)), poll_(poll) {}

Result<WatchedFolderSource> WatchedFolderSource::start(const std::filesystem::path& folder,
                                                       std::chrono::duration<double> poll) {
  WatchedFolderSource source(folder, poll);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    source.taken_.insert(entry.path().string());
  }
  if (ec) {
    return Error{ErrorCode::IoError, folder.string() + ": cannot watch: " + ec.message()};
  }
  return source;
}

std::optional<SourceItem> WatchedFolderSource::poll() {
  if (ready_.empty()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string path = entry.path().string();
      if (taken_.count(path) || !entry.is_regular_file(ec) ||
          !vision::hasImageExtension(entry.path())) {
        continue;
      }
      const std::uintmax_t size = entry.file_size(ec);
      auto it = pending_sizes_.find(path);
      if (it != pending_sizes_.end() && it->second == size && size > 0) {
        ready_.push_back(path);
      } else {
        pending_sizes_[path] = size;
      }
    }
    // Taken from the back: the smallest name first.
    std::sort(ready_.rbegin(), ready_.rend());
  }
  if (ready_.empty()) return std::nullopt;
  const std::string path = ready_.back();
  ready_.pop_back();
  taken_.insert(path);
  pending_sizes_.erase(path);
  return imageItem(path);
}

Result<std::optional<SourceItem>> WatchedFolderSource::next() {
  while (true) {
    if (auto item = poll()) return item;
    std::this_thread::sleep_for(poll_);
  }
}

struct CameraSource::Device {
  cv::VideoCapture capture;
};

CameraSource::CameraSource(int index, std::unique_ptr<Device> device)
    : index_(index), device_(std::move(device)) {}
CameraSource::CameraSource(CameraSource&&) noexcept = default;
CameraSource& CameraSource::operator=(CameraSource&&) noexcept = default;
CameraSource::~CameraSource() = default;

Result<CameraSource> CameraSource::open(int index) {
  auto device = std::make_unique<Device>();
  if (!device->capture.open(index) || !device->capture.isOpened()) {
    return Error{ErrorCode::IoError,
                 "camera " + std::to_string(index) + ": cannot open (no such device?)"};
  }
  return CameraSource(index, std::move(device));
}

Result<std::optional<SourceItem>> CameraSource::next() {
  const std::string name = "camera " + std::to_string(index_);
  // Drivers queue a few frames; dropping them makes the frame the one seen at the key press.
  for (int i = 0; i < 4; ++i) device_->capture.grab();
  cv::Mat frame;
  SourceItem item;
  item.kind = SourceItem::Kind::Image;
  item.source = "camera" + std::to_string(index_) + " frame " + std::to_string(++frames_);
  if (!device_->capture.read(frame)) {
    item.image = Error{ErrorCode::IoError, name + ": no frame"};
  } else {
    item.image = vision::checkedColorImage(frame, name);
  }
  return std::optional<SourceItem>(std::move(item));
}

TypedLinesSource::TypedLinesSource(std::istream& in,
                                   Schema schema,
                                   CameraSource* camera,
                                   std::function<void()> before_line)
    : TypedLinesSource(
          in, [fixed = std::move(schema)] { return fixed; }, camera, std::move(before_line)) {}

TypedLinesSource::TypedLinesSource(std::istream& in,
                                   std::function<Schema()> schema,
                                   CameraSource* camera,
                                   std::function<void()> before_line)
    : in_(&in), schema_(std::move(schema)), camera_(camera), before_line_(std::move(before_line)) {}

Result<std::optional<SourceItem>> TypedLinesSource::next() {
  std::string line;
  while (true) {
    if (before_line_) before_line_();
    if (!std::getline(*in_, line)) return std::optional<SourceItem>();
    ++line_number_;
    const std::string text = trimmed(line);
    if (text.empty()) {
      if (camera_) return camera_->next();
      continue;
    }
    if (text[0] == '#') continue;
    std::istringstream words(text);
    std::string first;
    words >> first;
    if (first == "quit" || first == "exit") return std::optional<SourceItem>();
    if (first == "undo" || first == "show" || first == "help") {
      SourceItem item;
      item.kind = SourceItem::Kind::Command;
      item.command = first;
      item.source = "stdin:" + std::to_string(line_number_);
      return std::optional<SourceItem>(std::move(item));
    }
    // A line naming an image file is a picture of the object.
    std::error_code ec;
    if (vision::hasImageExtension(text) || std::filesystem::is_regular_file(text, ec)) {
      return std::optional<SourceItem>(imageItem(text));
    }
    auto values = parseValues(line, schema_());
    if (!values) {
      return Error{values.error().code,
                   "input line " + std::to_string(line_number_) + ": " + values.error().message};
    }
    SourceItem item;
    item.source = "stdin:" + std::to_string(line_number_);
    item.values = std::move(*values);
    return std::optional<SourceItem>(std::move(item));
  }
}

Result<std::vector<double>> parseValues(const std::string& line, const Schema& schema) {
  std::string text = line;
  for (char& c : text) {
    if (c == ',' || c == ';') c = ' ';
  }
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      return Error{ErrorCode::InvalidInput,
                   "'" + token + "' is not a number (type " + std::to_string(schema.valueCount()) +
                       " values for " + schema.describe() + ", or undo, show, help, quit)"};
    }
  }
  if (auto status = schema.validateObject(values); !status) return status.error();
  return values;
}

}  // namespace hybridcat::session
