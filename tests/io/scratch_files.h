#pragma once

// Scratch directories and file contents for the store tests.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hybridcat::io::testing {

/// An empty directory of its own under the temporary directory, `prefix` and `name` naming it.
inline std::filesystem::path scratchDirectory(const std::string& prefix, const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The bytes of a file, to tell that it was left unchanged.
inline std::string fileContents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace hybridcat::io::testing
