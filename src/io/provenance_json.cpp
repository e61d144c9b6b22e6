#include "hybridcat/io/provenance_json.h"

namespace hybridcat::io {

nlohmann::json provenanceToJson(const Provenance& p) {
  nlohmann::json out = {
      {"hybridcat", p.hybridcat}, {"format", p.format}, {"format_version", p.format_version}};
  if (!p.configuration.empty()) out["configuration"] = p.configuration;
  if (p.seed) out["seed"] = *p.seed;
  out["time"] = p.time;
  out["host"] = p.host;
  return out;
}

}  // namespace hybridcat::io
