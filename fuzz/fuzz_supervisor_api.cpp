// The API's request bodies (serve: POST /api/objects, /api/objects/{id}/reward): any JSON the
// HTTP layer hands over gets a reply, 2xx or an error with a message, never a crash. The
// input's first line is the object's body, the rest the reward's.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fuzz_input.h"
#include "hybridcat/server/supervisor_api.h"

namespace {

using namespace hybridcat;

server::SupervisorApi& api() {
  static std::unique_ptr<server::SupervisorApi> instance = [] {
    const auto path = std::filesystem::temp_directory_path() /
                      ("hybridcat_fuzz_api_" + std::to_string(::getpid()) + ".db");
    std::filesystem::remove(path);
    auto session = session::Session::create(path.string(), session::NewStore{}).value();
    return server::SupervisorApi::create(std::move(session),
                                         [] { return vision::Perception::withShippedModels(); })
        .value();
  }();
  return *instance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  const auto newline = text.find('\n');
  const auto object = nlohmann::json::parse(text.substr(0, newline), nullptr, false);
  if (object.is_discarded()) return 0;  // the HTTP layer answers 400 before the API
  server::SupervisorApi& supervisor = api();
  const server::Reply shown = supervisor.presentValues(object);
  if (shown.status >= 300) return 0;
  const auto answer = newline == std::string_view::npos
                          ? nlohmann::json::object()
                          : nlohmann::json::parse(text.substr(newline + 1), nullptr, false);
  const std::string id = shown.body.value("id", "");
  if (answer.is_discarded() || supervisor.reward(id, answer).status >= 300) {
    (void)supervisor.discard(id);
  }
  return 0;
}
