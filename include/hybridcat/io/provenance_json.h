#pragma once

#include <nlohmann/json.hpp>

#include "hybridcat/core/provenance.h"

namespace hybridcat::io {

/// {"hybridcat": "0.1.0", "format": "hybridcat-sort", "format_version": 1, "configuration":
/// "default", "seed": 1, "time": "2026-12-16T20:50:00Z", "host": "lab-pc"}; configuration and
/// seed only when they apply. Every JSON record the tool writes has it as "provenance".
nlohmann::json provenanceToJson(const Provenance& provenance);

}  // namespace hybridcat::io
