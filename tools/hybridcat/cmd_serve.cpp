// hybridcat serve: the supervisor's web page and JSON API (docs/api.md) on one knowledge store.

#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/server/folder_feeder.h"
#include "hybridcat/server/http_server.h"
#include "hybridcat/session/color_corrections.h"
#include "model_adaptation.h"
#include "perception_flags.h"
#include "store_flags.h"

namespace hybridcat::cli {
namespace {

struct ServeOptions {
  std::string kb;
  StoreFlags store;
  server::ServerOptions http;
  std::string token_file;
  std::size_t max_upload_mb = 20;
  std::string watch;
  double poll_seconds = 0.5;
  int camera = -1;
  double min_similarity = 0.5;
  bool all_objects = false;
  std::string corrections;
  std::string adapt_into;
  PerceptionFlags perception;
};

Result<std::string> readToken(const std::string& path) {
  std::ifstream in(path);
  std::string token;
  if (!in || !std::getline(in, token))
    return Error{ErrorCode::IoError, path + ": cannot read the token"};
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  if (token.empty()) return Error{ErrorCode::InvalidInput, path + ": the token is empty"};
  return token;
}

// SIGINT and SIGTERM stop the server from a thread of their own (stop() is not safe in a
// signal handler); the other threads never see them. SIGUSR1 ends that thread when the server
// stopped otherwise.
class StopOnSignal {
 public:
  explicit StopOnSignal(server::HttpServer& server) {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    sigaddset(&signals_, SIGUSR1);
    pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
    waiter_ = std::thread([this, &server] {
      int signal = 0;
      sigwait(&signals_, &signal);
      if (signal == SIGINT || signal == SIGTERM) server.stop();
    });
  }
  ~StopOnSignal() {
    pthread_kill(waiter_.native_handle(), SIGUSR1);
    waiter_.join();
  }

 private:
  sigset_t signals_{};
  std::thread waiter_;
};

int runServe(ServeOptions o) {
  if (auto missing = missingPath(o.token_file, "--token-file", PathKind::File)) {
    return reportError(*missing);
  }
  if (auto missing = missingPath(o.watch, "--watch", PathKind::Directory)) {
    return reportError(*missing);
  }
  if (!o.token_file.empty()) {
    auto token = readToken(o.token_file);
    if (!token) return reportError(token.error());
    o.http.token = *token;
  }
  o.http.max_upload_bytes = o.max_upload_mb << 20;
  // Before the store: a labels file that cannot be kept must not leave a new, empty store.
  if (!o.corrections.empty()) {
    if (auto corrections = session::ColorCorrections::open(o.corrections); !corrections) {
      return reportError(corrections.error());
    }
  }
  // --adapt-into DIR: DIR's models, where an earlier run adapted them there, from the start.
  const std::string base_models = o.perception.models;
  auto starting = startingPerception(o.perception, o.adapt_into);
  if (!starting) return reportError(starting.error());
  o.perception = std::move(*starting);
  auto task = o.store.existingTask(o.kb);
  if (!task) return reportError(task.error());
  bool created = false;
  auto session = session::Session::openOrCreate(
      o.kb,
      [&]() -> Result<session::NewStore> {
        auto start = o.store.newStore(std::nullopt);
        if (!start) return start;
        auto schema = newStoreSchema(o.perception, start->schema);
        if (!schema) return schema.error();
        start->schema = std::move(*schema);
        return start;
      },
      !o.store.learner.overrides.empty(), &created, o.store.wait(), *task);
  if (!session) return reportError(session.error());
  if (created) std::cerr << "created " << o.kb << " for " << session->schema().describe() << '\n';
  reportTask(session->store());
  if (auto widened = widenStoreToModels(o.perception, *session, false); !widened)
    return reportError(widened.error());
  server::ApiOptions api_options;
  api_options.graph_min_similarity = o.min_similarity;
  api_options.all_objects = o.all_objects;
  api_options.corrections = o.corrections;
  if (!o.adapt_into.empty()) {
    // Always from the models the person gave: the directory's own already hold the pictures.
    api_options.adapt = [&o, base_models]() -> Result<server::AdaptedPerception> {
      auto adapted = adaptToCorrections(o.corrections, base_models, o.adapt_into);
      if (!adapted) return adapted.error();
      PerceptionFlags flags = o.perception;
      flags.models = o.adapt_into;
      std::cerr << "adapted the models to " << adapted->photos
                << (adapted->photos == 1 ? " picture of " : " pictures of ") << o.corrections
                << " in " << o.adapt_into << '\n';
      return server::AdaptedPerception{[flags] { return flags.resolve(); }, adapted->photos,
                                       adapted->new_colors};
    };
  }
  auto api = server::SupervisorApi::create(
      std::move(*session), [&o] { return o.perception.resolve(); }, api_options);
  if (!api) return reportError(api.error());
  if (o.camera >= 0) {
    auto camera = session::CameraSource::open(o.camera);
    if (!camera) return reportError(camera.error());
    (*api)->attachCamera(std::make_unique<session::CameraSource>(std::move(*camera)));
  }
  auto http = server::HttpServer::bind(**api, o.http);
  if (!http) return reportError(http.error());
  StopOnSignal stop(**http);
  std::optional<server::FolderFeeder> feeder;
  if (!o.watch.empty()) {
    const auto poll = std::chrono::milliseconds(static_cast<long>(o.poll_seconds * 1000));
    auto folder = session::WatchedFolderSource::start(o.watch, poll);
    if (!folder) return reportError(folder.error());
    feeder.emplace(**api, std::move(*folder), poll, [](const std::string& message) {
      std::cerr << "hybridcat: " << message << '\n';
    });
    std::cerr << "watching " << o.watch << " for new images\n";
  }
  std::cout << "serving " << o.kb << " at " << (*http)->url() << std::endl;
  if (auto status = (*http)->run(); !status) return reportError(status.error());
  std::cerr << "stopped; every answered step is stored in " << o.kb << '\n';
  return kExitOk;
}

}  // namespace

void addServeCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<ServeOptions>();
  auto* command = app.add_subcommand(
      "serve",
      "The supervisor in a browser and a JSON API for robots (docs/api.md): objects in, "
      "decisions with their reasons out, rewards back, every step stored before it is "
      "acknowledged");
  command->add_option("--kb", o->kb, "the knowledge store (SQLite); created if missing")
      ->required();
  command
      ->add_option("--bind", o->http.host,
                   "the address to listen on; other than the loopback "
                   "one it needs --token")
      ->capture_default_str();
  command->add_option("--port", o->http.port, "the port (0: any free one)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  auto* token = command->add_option("--token", o->http.token,
                                    "a secret every request must carry (Authorization: Bearer, "
                                    "or ?token= in the page's address)");
  command->add_option("--token-file", o->token_file, "read the token from this file's first line")
      ->excludes(token);
  command->add_option("--max-upload-mb", o->max_upload_mb, "largest upload, in megabytes")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  command->add_option("--watch", o->watch, "show every new image that appears in this folder");
  command->add_option("--poll", o->poll_seconds, "seconds between looks into the --watch folder")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 60.0));
  command->add_option("--camera", o->camera,
                      "camera N (OpenCV index): the page's button takes a frame of it");
  command
      ->add_option("--min-similarity", o->min_similarity,
                   "the graph's dashed edges join categories at least this similar")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--all-objects", o->all_objects,
                    "show every object of a picture, one after the other from left to right, "
                    "each as soon as the one before is answered (the page draws them "
                    "numbered); otherwise the largest alone");
  auto* corrections =
      command->add_option("--corrections", o->corrections,
                          "keep the objects whose color a person corrects in the page (\"the color "
                          "is really\") as pictures beside this labels file (file,color,shape), "
                          "for hybridcat train --adapt --photos FILE.csv");
  command
      ->add_option("--adapt-into", o->adapt_into,
                   "once a picture whose color was corrected is answered, adapt the models "
                   "(--models, or the shipped ones) to every picture of the --corrections file, "
                   "write them into this directory and perceive the next pictures with them; "
                   "a later server with the same flags starts with them")
      ->needs(corrections);
  addStoreFlags(*command, o->store);
  addPerceptionFlags(*command, o->perception);
  command->footer(
      "Open the printed address in a browser. Ctrl-C stops the server; a decision not yet "
      "answered is dropped, every answered one is stored.");
  command->callback([o, &runner] { runner = [o] { return runServe(*o); }; });
}

}  // namespace hybridcat::cli
