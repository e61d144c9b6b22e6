#include "hybridcat/core/provenance.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <ctime>

#include "hybridcat/version.h"

namespace hybridcat {
namespace {

std::string hostName() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "unknown";
  return name.data();
}

}  // namespace

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

Provenance makeProvenance(std::string format,
                          int format_version,
                          std::string configuration,
                          std::optional<std::uint64_t> seed) {
  return {kVersion, std::move(format), format_version, std::move(configuration),
          seed,     utcNow(),          hostName()};
}

std::string provenanceComment(const Provenance& p) {
  std::string line = "# hybridcat " + p.hybridcat;
  line.append("; format ").append(p.format).append(" ").append(std::to_string(p.format_version));
  if (!p.configuration.empty()) line.append("; configuration ").append(p.configuration);
  if (p.seed) line.append("; seed ").append(std::to_string(*p.seed));
  line.append("; time ").append(p.time).append("; host ").append(p.host);
  return line;
}

}  // namespace hybridcat
