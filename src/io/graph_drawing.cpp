#include "hybridcat/io/graph_drawing.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <utility>

namespace hybridcat::io {
namespace {

// Removes the temporary DOT file however the drawing ends.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path) : path_(std::move(path)) {}
  TemporaryFile(TemporaryFile&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  TemporaryFile& operator=(TemporaryFile&&) = delete;
  ~TemporaryFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

Result<TemporaryFile> writeTemporary(const std::string& text) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "hybridcat-graph-XXXXXX").string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return Error{ErrorCode::IoError, "cannot create a temporary file for the graph"};
  TemporaryFile file{pattern};
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n <= 0) {
      ::close(fd);
      return Error{ErrorCode::IoError, pattern + ": cannot write the graph"};
    }
    written += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return file;
}

}  // namespace

Result<std::string> drawDot(const std::string& dot, std::string_view format) {
  if (format != "svg" && format != "png") {
    return Error{ErrorCode::InvalidArgument,
                 "graph format '" + std::string(format) + "': use svg or png"};
  }
  auto input = writeTemporary(dot);
  if (!input) return input.error();
  // The path is ours (mkstemp: letters, digits and '/'), so it needs no quoting beyond this.
  const std::string command =
      "dot -T" + std::string(format) + " '" + input->path() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return Error{ErrorCode::IoError, "cannot start Graphviz 'dot'"};
  std::string drawing;
  char buffer[1 << 14];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) drawing.append(buffer, n);
  const int status = ::pclose(pipe.release());
  if (status != 0 || drawing.empty()) {
    return Error{ErrorCode::IoError,
                 "Graphviz 'dot' failed drawing the graph (is graphviz installed?)"};
  }
  return drawing;
}

}  // namespace hybridcat::io
