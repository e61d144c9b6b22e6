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

/// A file of this process holding exactly the given bytes; `name` ends it (".csv", ".db").
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("hybridcat_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace hybridcat::fuzz
