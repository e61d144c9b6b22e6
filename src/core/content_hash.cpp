#include "hybridcat/core/content_hash.h"

#include <cstdint>

namespace hybridcat {

std::string contentHash(std::string_view bytes) {
  // FNV-1a, 64 bits: the offset basis and prime of its published definition.
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= 1099511628211ULL;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out = "fnv1a-64:";
  for (int shift = 60; shift >= 0; shift -= 4) out.push_back(kDigits[(hash >> shift) & 0xF]);
  return out;
}

}  // namespace hybridcat
