#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"

namespace hybridcat::session {

/// One thing a source hands to a session: an object, as feature values or as a picture to
/// perceive, or a command a person typed.
struct SourceItem {
  enum class Kind { Values, Image, Command };
  Kind kind = Kind::Values;
  /// Where it came from, for the episode log: "stdin:4", a stream's "name:row type", a
  /// picture's path and content hash ("photos/a.png (fnv1a-64:...)", core/content_hash.h).
  std::string source;
  std::vector<double> values;         ///< Kind::Values
  Result<cv::Mat> image = cv::Mat();  ///< Kind::Image: the checked picture, or why it is unusable
  std::optional<ActionId> correct_action;  ///< when the source knows the right action
  std::string command;                     ///< Kind::Command: "undo", "show" or "help"
  /// A name of this object that stays the same when the source is read again (a stream's
  /// absolute path and row), so that a restarted session stores it once; empty when none.
  std::string request_id;
};

/// Where objects come from. next() gives the next item, nothing when the source has ended,
/// or an error for one bad item; a source stays usable after an error.
class ObjectSource {
 public:
  virtual ~ObjectSource() = default;
  virtual Result<std::optional<SourceItem>> next() = 0;
};

/// The objects of a CSV stream (docs/file_formats.md), each with its correct action.
class StreamSource final : public ObjectSource {
 public:
  StreamSource(ObjectStream stream, std::string name);
  Result<std::optional<SourceItem>> next() override;

 private:
  ObjectStream stream_;
  std::string name_;
  std::size_t index_ = 0;
};

/// Image files, one after another.
class ImageFilesSource final : public ObjectSource {
 public:
  explicit ImageFilesSource(std::vector<std::string> paths);
  Result<std::optional<SourceItem>> next() override;

 private:
  std::vector<std::string> paths_;
  std::size_t index_ = 0;
};

/// Every new picture that appears in a folder. Files there when it starts are old pictures, not
/// objects. A file is taken once its size has stayed the same for one poll, so a copy in
/// progress is not read; new files are taken in name order. next() waits for one.
class WatchedFolderSource final : public ObjectSource {
 public:
  static Result<WatchedFolderSource> start(const std::filesystem::path& folder,
                                           std::chrono::duration<double> poll);
  Result<std::optional<SourceItem>> next() override;
  /// One look into the folder without waiting: the next new picture, or nothing yet.
  std::optional<SourceItem> poll();

 private:
  WatchedFolderSource(std::filesystem::path folder, std::chrono::duration<double> poll);
  std::filesystem::path folder_;
  std::chrono::duration<double> poll_;
  std::set<std::string> taken_;
  std::map<std::string, std::uintmax_t> pending_sizes_;
  std::vector<std::string> ready_;
};

/// A camera through OpenCV's videoio: next() takes the newest frame.
class CameraSource final : public ObjectSource {
 public:
  static Result<CameraSource> open(int index);
  CameraSource(CameraSource&&) noexcept;
  CameraSource& operator=(CameraSource&&) noexcept;
  ~CameraSource() override;
  Result<std::optional<SourceItem>> next() override;

 private:
  struct Device;
  CameraSource(int index, std::unique_ptr<Device> device);
  int index_;
  std::size_t frames_ = 0;
  std::unique_ptr<Device> device_;
};

/// Lines a person types or a script pipes, one object per line: the path of an image of it, or
/// its feature values (white space, commas or semicolons between them). Blank lines and lines
/// starting with '#' are skipped, or with a camera an empty line takes a frame from it; "undo",
/// "show" and "help" are commands; "quit", "exit" or the end of input end the source.
/// `before_line` is called before each line is read (a prompt).
class TypedLinesSource final : public ObjectSource {
 public:
  TypedLinesSource(std::istream& in,
                   Schema schema,
                   CameraSource* camera = nullptr,
                   std::function<void()> before_line = {});
  /// Values are read for the schema `schema()` gives when their line is read: a session's
  /// store may widen between two lines (a color a person named).
  TypedLinesSource(std::istream& in,
                   std::function<Schema()> schema,
                   CameraSource* camera = nullptr,
                   std::function<void()> before_line = {});
  Result<std::optional<SourceItem>> next() override;

 private:
  std::istream* in_;
  std::function<Schema()> schema_;
  CameraSource* camera_;
  std::function<void()> before_line_;
  std::size_t line_number_ = 0;
};

/// Reads feature values separated by white space, commas or semicolons, and checks them
/// against the schema; the error names what is wrong.
Result<std::vector<double>> parseValues(const std::string& line, const Schema& schema);

}  // namespace hybridcat::session
