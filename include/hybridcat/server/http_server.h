#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/server/supervisor_api.h"

namespace hybridcat::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  ///< 0: any free port
  /// Every request must carry it (header "Authorization: Bearer TOKEN" or "?token=TOKEN") when
  /// set. Required for an address other than the loopback one.
  std::string token;
  std::size_t max_upload_bytes = std::size_t{20} << 20;
};

/// Whether `host` names the loopback interface only (127.x.x.x, ::1, localhost).
bool isLoopback(const std::string& host);

/// The supervisor's web page and JSON API over HTTP (docs/api.md), on cpp-httplib. The page and
/// its scripts are compiled in; no request path ever reaches the file system.
class HttpServer {
 public:
  /// Binds the address: refuses a non-loopback host without a token, a port in use, and limits
  /// out of range.
  static Result<std::unique_ptr<HttpServer>> bind(SupervisorApi& api, ServerOptions options);
  ~HttpServer();

  int port() const;
  /// The page's address, with the token when one is needed.
  std::string url() const;

  /// Serves until stop() is called (from another thread or a signal handler's thread).
  Status run();
  void stop();

 private:
  struct Impl;
  explicit HttpServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hybridcat::server
