#include "hybridcat/server/http_server.h"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <utility>

#include "web_assets.h"

namespace hybridcat::server {
namespace {

using nlohmann::json;

constexpr auto kKeepAlive = std::chrono::seconds(10);
const char* const kDecisionId = "([A-Za-z0-9-]{1,64})";

void send(httplib::Response& res, const Reply& reply) {
  res.status = reply.status;
  res.set_content(reply.body.dump(), "application/json");
}

void sendError(httplib::Response& res, int status, const std::string& message) {
  send(res, {status, {{"error", message}}});
}

// Compares in time independent of where the strings differ.
bool sameSecret(const std::string& given, const std::string& token) {
  if (given.size() != token.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i) {
    diff |= static_cast<unsigned char>(given[i] ^ token[i]);
  }
  return diff == 0;
}

bool authorized(const httplib::Request& req, const std::string& token) {
  if (token.empty()) return true;
  const std::string header = req.get_header_value("Authorization");
  if (header.rfind("Bearer ", 0) == 0 && sameSecret(header.substr(7), token)) return true;
  return req.has_param("token") && sameSecret(req.get_param_value("token"), token);
}

// An upload's name as the episode log shows it: the file name only, printable, short.
std::string uploadName(const std::string& filename) {
  std::string name = filename.substr(filename.find_last_of("/\\") + 1);
  std::erase_if(name, [](char c) { return static_cast<unsigned char>(c) < 32 || c == 127; });
  if (name.size() > 100) name.resize(100);
  return "upload:" + (name.empty() ? std::string("picture") : name);
}

Result<json> parseBody(const httplib::Request& req) {
  try {
    return json::parse(req.body);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    return Error{ErrorCode::ParseError, std::string("the body is not JSON: ") + e.what()};
  }
}

}  // namespace

bool isLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

struct HttpServer::Impl {
  SupervisorApi* api = nullptr;
  ServerOptions options;
  httplib::Server http;
  int port = 0;

  void routes();
  void postObject(const httplib::Request& req, httplib::Response& res);
  void events(httplib::Response& res);
};

void HttpServer::Impl::routes() {
  http.set_payload_max_length(options.max_upload_bytes);
  http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (authorized(req, options.token)) return httplib::Server::HandlerResponse::Unhandled;
    sendError(res, 401, "this server needs its token (Authorization: Bearer TOKEN, or ?token=)");
    return httplib::Server::HandlerResponse::Handled;
  });
  // httplib answers some failures itself (413 for a body over the limit, 400 for a malformed
  // request) with no body; every answer of this server says what was wrong.
  http.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 413) {
      sendError(
          res, 413,
          "the upload is larger than " + std::to_string(options.max_upload_bytes >> 20) + " MB");
    } else if (res.status == 404) {
      sendError(res, 404, "no such page or API: " + req.path);
    } else {
      sendError(res, res.status,
                "the request was refused (HTTP " + std::to_string(res.status) + ")");
    }
  });
  http.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
        std::string what = "unknown error";
        try {
          std::rethrow_exception(std::move(error));
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        sendError(res, 500, "internal error: " + what);
      });

  for (const char* path : {"/", "/app.js", "/style.css"}) {
    http.Get(path, [](const httplib::Request& req, httplib::Response& res) {
      const WebAsset* asset = findWebAsset(req.path);
      res.set_header("Cache-Control", "no-cache");
      res.set_content(asset->body.data(), asset->body.size(),
                      std::string(asset->content_type).c_str());
    });
  }
  http.Get("/api/state",
           [this](const httplib::Request&, httplib::Response& res) { send(res, api->state()); });
  http.Get("/api/knowledge", [this](const httplib::Request&, httplib::Response& res) {
    send(res, api->knowledge());
  });
  http.Get("/api/history",
           [this](const httplib::Request&, httplib::Response& res) { send(res, api->history()); });
  http.Get("/api/graph.svg", [this](const httplib::Request&, httplib::Response& res) {
    auto svg = api->graphSvg();
    if (!svg) return sendError(res, 500, svg.error().message);
    res.set_header("Cache-Control", "no-store");
    res.set_content(*svg, "image/svg+xml");
  });
  http.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) { events(res); });
  http.Get(
      std::string("/api/objects/") + kDecisionId + "/(photo|silhouette|quarters|shape|scene)\\.png",
      [this](const httplib::Request& req, httplib::Response& res) {
        auto png = api->figurePng(req.matches[1], req.matches[2].str());
        if (!png) return sendError(res, 404, "no picture of decision " + req.matches[1].str());
        res.set_header("Cache-Control", "no-store");
        res.set_content(*png, "image/png");
      });
  http.Post("/api/objects",
            [this](const httplib::Request& req, httplib::Response& res) { postObject(req, res); });
  http.Post(std::string("/api/objects/") + kDecisionId + "/reward",
            [this](const httplib::Request& req, httplib::Response& res) {
              auto body = parseBody(req);
              if (!body) return sendError(res, 400, body.error().message);
              send(res, api->reward(req.matches[1], *body));
            });
  http.Post(std::string("/api/objects/") + kDecisionId + "/color",
            [this](const httplib::Request& req, httplib::Response& res) {
              auto body = parseBody(req);
              if (!body) return sendError(res, 400, body.error().message);
              send(res, api->correctColor(req.matches[1], *body));
            });
  http.Post(std::string("/api/objects/") + kDecisionId + "/discard",
            [this](const httplib::Request& req, httplib::Response& res) {
              send(res, api->discard(req.matches[1]));
            });
  http.Post("/api/camera", [this](const httplib::Request&, httplib::Response& res) {
    send(res, api->takeFrame());
  });
  http.Post("/api/undo",
            [this](const httplib::Request&, httplib::Response& res) { send(res, api->undo()); });
}

// JSON feature values, a picture as a multipart form's "image" field, or a picture as the raw
// body.
void HttpServer::Impl::postObject(const httplib::Request& req, httplib::Response& res) {
  if (req.is_multipart_form_data()) {
    if (!req.has_file("image")) return sendError(res, 400, "the form has no \"image\" field");
    const httplib::MultipartFormData file = req.get_file_value("image");
    const std::string request_id =
        req.has_file("request_id") ? req.get_file_value("request_id").content : "";
    return send(res, api->presentEncodedImage(file.content, uploadName(file.filename), request_id));
  }
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind("application/json", 0) == 0) {
    auto body = parseBody(req);
    if (!body) return sendError(res, 400, body.error().message);
    return send(res, api->presentValues(*body));
  }
  if (type.rfind("image/", 0) == 0 || type.rfind("application/octet-stream", 0) == 0) {
    const std::string name = req.has_param("name") ? req.get_param_value("name") : "picture";
    const std::string request_id =
        req.has_param("request_id") ? req.get_param_value("request_id") : "";
    return send(res, api->presentEncodedImage(req.body, uploadName(name), request_id));
  }
  sendError(res, 415,
            "send feature values as application/json, or a picture as multipart/form-data "
            "(field \"image\") or as image/*");
}

// Server-sent events: one "data:" line per change, and a comment now and then so that a
// closed page is noticed and its connection freed.
void HttpServer::Impl::events(httplib::Response& res) {
  res.set_header("Cache-Control", "no-cache");
  auto seen = std::make_shared<std::uint64_t>(api->events().latest());
  auto first = std::make_shared<bool>(true);
  res.set_chunked_content_provider(
      "text/event-stream", [this, seen, first](std::size_t, httplib::DataSink& sink) {
        std::string chunk;
        if (*first) {
          chunk = "retry: 1000\n\n";
          *first = false;
        } else {
          auto message = api->events().waitAfter(
              *seen, std::chrono::duration_cast<std::chrono::milliseconds>(kKeepAlive));
          if (api->events().closed()) {
            sink.done();
            return false;
          }
          if (message) {
            *seen = message->sequence;
            chunk = "data: " + message->data + "\n\n";
          } else {
            chunk = ": still here\n\n";
          }
        }
        return sink.write(chunk.data(), chunk.size());
      });
}

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HttpServer::~HttpServer() { stop(); }

Result<std::unique_ptr<HttpServer>> HttpServer::bind(SupervisorApi& api, ServerOptions options) {
  if (!isLoopback(options.host) && options.token.empty()) {
    return Error{ErrorCode::InvalidArgument,
                 "--bind " + options.host +
                     " lets other machines in: give a --token (or --token-file) they must send"};
  }
  if (options.port < 0 || options.port > 65535) {
    return Error{ErrorCode::InvalidArgument,
                 "port " + std::to_string(options.port) + " is not in [0, 65535]"};
  }
  if (options.max_upload_bytes < 1024) {
    return Error{ErrorCode::InvalidArgument, "the upload limit must be at least 1 KB"};
  }
  auto impl = std::make_unique<Impl>();
  impl->api = &api;
  impl->options = std::move(options);
  impl->routes();
  const std::string& host = impl->options.host;
  impl->port = impl->options.port == 0
                   ? impl->http.bind_to_any_port(host)
                   : (impl->http.bind_to_port(host, impl->options.port) ? impl->options.port : -1);
  if (impl->port <= 0) {
    return Error{ErrorCode::IoError, "cannot listen on " + host + ":" +
                                         std::to_string(impl->options.port) +
                                         " (in use, or not an address of this machine)"};
  }
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

int HttpServer::port() const { return impl_->port; }

std::string HttpServer::url() const {
  const std::string& host = impl_->options.host;
  const std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  std::string url = "http://" + shown + ":" + std::to_string(impl_->port) + "/";
  if (!impl_->options.token.empty()) url += "?token=" + impl_->options.token;
  return url;
}

Status HttpServer::run() {
  if (!impl_->http.listen_after_bind()) {
    if (impl_->api->events().closed()) return Ok{};
    return Error{ErrorCode::IoError, "the server stopped listening"};
  }
  return Ok{};
}

void HttpServer::stop() {
  if (!impl_) return;
  impl_->api->events().close();
  impl_->http.stop();
}

}  // namespace hybridcat::server
