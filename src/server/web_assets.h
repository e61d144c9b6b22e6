#pragma once

#include <string_view>

namespace hybridcat::server {

/// A file of the supervisor's page, compiled in from src/server/web.
struct WebAsset {
  std::string_view path;  ///< "/", "/app.js", "/style.css"
  std::string_view content_type;
  std::string_view body;
};

/// The asset served at `path`, or nullptr.
const WebAsset* findWebAsset(std::string_view path);

}  // namespace hybridcat::server
