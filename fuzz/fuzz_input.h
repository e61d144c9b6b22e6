#pragma once
// What the harnesses share: the fuzzer's bytes as text, and as a file for readers that take a
// path (each harness process writes its own file, so parallel jobs do not collide).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace hybridcat::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A file of this process holding exactly the given bytes, removed when it goes out of scope;
/// `name` ends it (".csv", ".db").
class InputFile {
 public:
  InputFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
    // In memory where the system has it: the store harness writes and opens a file per
    // execution, twice as fast there as on a disk (1,500 against 750 a second from its seeds).
    std::error_code error;
    const std::filesystem::path folder = std::filesystem::is_directory("/dev/shm", error)
                                             ? std::filesystem::path("/dev/shm")
                                             : std::filesystem::temp_directory_path();
    path_ = (folder / ("hybridcat_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~InputFile() {
    std::error_code error;
    std::filesystem::remove(path_, error);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace hybridcat::fuzz
