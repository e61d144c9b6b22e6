#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace hybridcat {

/// What made a record, so that a CSV or JSON file found later can be traced: the hybridcat
/// version, the record's format and its version, the configuration and seed it was made with,
/// when and on which host.
struct Provenance {
  std::string hybridcat;  ///< the library's version, e.g. "0.1.0"
  std::string format;     ///< e.g. "hybridcat-sort"
  int format_version = 1;
  std::string configuration;  ///< e.g. "default --set theta_mc=0.5"; empty when none applies
  std::optional<std::uint64_t> seed;
  std::string time;  ///< UTC, ISO 8601, when the record was made
  std::string host;  ///< the machine's host name
};

/// A record made now, on this host, by this build.
Provenance makeProvenance(std::string format,
                          int format_version,
                          std::string configuration = {},
                          std::optional<std::uint64_t> seed = std::nullopt);

/// The line a CSV record starts with: "# hybridcat 0.1.0; format hybridcat-sweep 1;
/// configuration default; seed 1; time 2026-12-16T20:50:00Z; host lab-pc". Readers of the
/// project's CSV files skip lines that start with '#'.
std::string provenanceComment(const Provenance& provenance);

/// The current time, UTC, ISO 8601: "2026-12-16T20:50:00Z".
std::string utcNow();

}  // namespace hybridcat
