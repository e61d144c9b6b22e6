// hybridcat session: the supervisor loop. Objects come in (image files, a watched folder, a
// camera, typed or piped feature vectors, or a CSV stream), the learner decides and explains, a
// person (or a file) rewards, and every step is stored before it is acknowledged.

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/core/object_stream.h"
#include "hybridcat/io/stream_csv.h"
#include "hybridcat/session/color_corrections.h"
#include "hybridcat/session/describe.h"
#include "hybridcat/session/image_perceiver.h"
#include "hybridcat/session/object_source.h"
#include "hybridcat/session/session.h"
#include "hybridcat/vision/debug_figures.h"
#include "hybridcat/vision/perception.h"
#include "model_adaptation.h"
#include "perception_flags.h"
#include "store_flags.h"

namespace hybridcat::cli {
namespace {

using namespace knowledge;

struct SessionOptions {
  std::string kb;
  std::string stream;
  std::string rewards;
  StoreFlags store;
  bool quiet = false;
  std::vector<std::string> images;
  std::string watch;
  double poll_seconds = 0.5;
  int camera = -1;
  std::size_t max_objects = 0;
  PerceptionFlags perception;
  bool all_objects = false;
  std::string figures;
  std::string corrections;
  std::string adapt_into;
};

// Keeps the current picture's object under the color a person names ("color brown"), or says
// why it cannot.
using ColorCorrector = std::function<Result<std::string>(const std::string& color)>;

// SIGINT and SIGTERM end a session between steps: the step under way is finished and stored
// (or, waiting for its reward, dropped), then the session stops with 128 + the signal. The
// handler only notes the signal; without SA_RESTART a blocking read returns at once.
volatile std::sig_atomic_t stop_signal = 0;

void noteStopSignal(int signal) { stop_signal = signal; }

void stopOnSignals() {
  struct sigaction action {};
  action.sa_handler = noteStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The exit of a session stopped by a signal, once its last step is stored.
int stopped(const session::Session& session) {
  std::cerr << "hybridcat: stopped by " << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
            << "; every answered step is stored (" << session.store().episodeCount()
            << " episodes in " << session.store().path() << ")\n";
  return 128 + stop_signal;
}

// Prints a session's steps; a line on stdout is an acknowledged, stored episode.
class Supervisor {
 public:
  Supervisor(session::Session session, bool interactive, bool quiet)
      : session_(std::move(session)), interactive_(interactive), quiet_(quiet) {}

  // One object: decide, explain, take the reward from `reward_line` (or from the source's
  // correct action), learn, store.
  int step(const std::vector<double>& values,
           const std::string& source,
           const std::function<std::optional<std::string>()>& reward_line,
           std::optional<ActionId> known_correct,
           const std::string& request_id = {},
           const ColorCorrector& correct_color = {},
           const std::function<bool(const std::string&)>& new_color = {}) {
    if (!request_id.empty()) {
      auto stored = session_.store().episodeForRequest(request_id);
      if (!stored) return reportError(stored.error());
      if (*stored) {
        ++already_stored_;
        return kExitOk;
      }
    }
    auto pending = session_.present(values, source, request_id);
    if (!pending) return reportError(pending.error());
    const Decision& decision = pending->decision;
    if (!quiet_) {
      std::cout << "object " << session_.learner().step() << " (" << source
                << "): " << session::describeFeatures(values, session_.schema()) << "\n  "
                << session::explainDecision(decision, session_.actions()) << '\n';
    }
    session::Feedback feedback;
    if (known_correct) {
      feedback = session::feedbackFromCorrect(decision, *known_correct);
    } else {
      while (true) {
        if (interactive_)
          std::cerr << "  reward (+, -, 0, a number in [-1, 1], or the right action)? "
                    << std::flush;
        const auto line = reward_line();
        if (!line && stop_signal != 0) return stopped(session_);
        if (!line) {
          return reportError({ErrorCode::InvalidInput, "input ended before the reward of object " +
                                                           std::to_string(decision.step) +
                                                           "; it was not stored"});
        }
        std::istringstream words(*line);
        std::string word;
        words >> word;
        if (word == "color") {
          std::string color;
          words >> color;
          Result<std::string> kept =
              correct_color ? correct_color(color)
                            : Result<std::string>(
                                  Error{ErrorCode::InvalidInput,
                                        "a color can be corrected only for a picture, and with "
                                        "--corrections FILE"});
          if (!kept) {
            if (!interactive_) return reportError(kept.error());
            std::cerr << "hybridcat: " << kept.error().message << '\n';
          } else {
            corrected_ = true;
          }
          if (kept && !quiet_) {
            std::cerr << "  kept " << *kept << " as " << color
                      << (adapts_live_ ? "" : " for the next train --adapt");
            if (new_color && new_color(color))
              std::cerr << ", which adds " << color << " as a color";
            std::cerr << '\n';
          }
          continue;
        }
        auto parsed = session::parseFeedback(word, decision, session_.actions());
        if (parsed) {
          feedback = *parsed;
          break;
        }
        if (!interactive_) return reportError(parsed.error());
        std::cerr << "hybridcat: " << parsed.error().message << '\n';
      }
    }
    auto episode = session_.answer(feedback);
    if (!episode) return reportError(episode.error());
    std::cout << "stored episode " << episode->id << ": " << source << " -> "
              << session_.actions().name(decision.action) << " (" << toString(decision.rule)
              << "), " << knowledge::formatRewardValue(feedback.reward)
              << session::describeEvents(episode->events) << std::endl;
    return kExitOk;
  }

  int command(const std::string& word) {
    const Learner& learner = session_.learner();
    if (word == "undo") {
      auto remaining = session_.undo();
      if (!remaining) return reportError(remaining.error());
      std::cout << "undid the last episode; " << *remaining << " remain" << std::endl;
    } else if (word == "show") {
      std::cout << learner.categoryCount() << " categories; weights";
      for (double w : learner.weights()) std::cout << ' ' << formatNumber(w, 3);
      std::cout << " (hybridcat kb --kb " << session_.store().path() << " show for more)"
                << std::endl;
    } else if (word == "help") {
      std::cout << "type " << session_.schema().valueCount() << " values ("
                << session_.schema().describe()
                << "), then the reward: + - 0, a word, or the right action; commands: undo, "
                   "show, help, quit\n";
    }
    return kExitOk;
  }

  const session::Session& session() const { return session_; }
  /// Whether a picture's color was corrected since the last call.
  bool takeCorrection() { return std::exchange(corrected_, false); }
  /// With --adapt-into the models adapt after each corrected picture, not at the next train.
  void adaptLive() { adapts_live_ = true; }
  /// The store and learner carried over to the features of `perception`'s models, where they
  /// widen them (widenStoreToModels()).
  Status widenTo(const PerceptionFlags& perception) {
    return widenStoreToModels(perception, session_, quiet_);
  }
  /// Objects skipped because an earlier run stored them.
  std::size_t alreadyStored() const { return already_stored_; }

 private:
  session::Session session_;
  std::size_t already_stored_ = 0;
  bool corrected_ = false;
  bool adapts_live_ = false;
  bool interactive_;
  bool quiet_;
};

using SourcePtr = std::unique_ptr<session::ObjectSource>;

// The object sources the options name, in the order they are used: the image files, then a
// watched folder or the typed lines (with the camera, opened already, an empty line takes a
// frame).
Result<std::vector<SourcePtr>> objectSources(const SessionOptions& o,
                                             std::function<Schema()> schema,
                                             bool interactive,
                                             std::optional<session::CameraSource>& camera) {
  std::vector<SourcePtr> sources;
  if (!o.images.empty()) sources.push_back(std::make_unique<session::ImageFilesSource>(o.images));
  if (!o.watch.empty()) {
    auto folder =
        session::WatchedFolderSource::start(o.watch, std::chrono::duration<double>(o.poll_seconds));
    if (!folder) return folder.error();
    if (!o.quiet) std::cerr << "watching " << o.watch << " for new images\n";
    sources.push_back(std::make_unique<session::WatchedFolderSource>(std::move(*folder)));
    return sources;
  }
  auto prompt = [interactive, with_camera = camera.has_value()] {
    if (interactive) {
      std::cerr << (with_camera ? "object (Enter: take a camera frame)? " : "object? ")
                << std::flush;
    }
  };
  sources.push_back(std::make_unique<session::TypedLinesSource>(
      std::cin, std::move(schema), camera ? &*camera : nullptr, prompt));
  return sources;
}

// With --all-objects: says how many objects a picture holds and in which order they come, and
// with --figures draws them numbered in that order.
Status showFrameObjects(const SessionOptions& o,
                        const std::string& source,
                        const cv::Mat& image,
                        const std::vector<vision::Percept>& percepts) {
  std::string figure;
  if (!o.figures.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.figures, ec);
    if (ec) return Error{ErrorCode::IoError, o.figures + ": cannot create: " + ec.message()};
    std::vector<vision::Segmentation> objects;
    for (const vision::Percept& percept : percepts) objects.push_back(percept.segmentation);
    const std::string stem = std::filesystem::path(source.substr(0, source.find(' '))).stem();
    figure = (std::filesystem::path(o.figures) / (stem + "_objects.png")).string();
    if (!cv::imwrite(figure, vision::drawSceneFigure(image, objects))) {
      return Error{ErrorCode::IoError, figure + ": cannot write"};
    }
  }
  if (!o.quiet) {
    std::cerr << source << ": " << percepts.size() << " object(s), taken left to right";
    if (!figure.empty()) std::cerr << " (numbered in " << figure << ")";
    std::cerr << "\n";
  }
  return Ok{};
}

// --adapt-into: the models the session started with, adapted to every picture of the
// corrections file (those of earlier sessions too), written into the directory; the session
// perceives with them from the next picture on, and the store widens to a color they add.
Status adaptSessionPerception(const SessionOptions& o,
                              PerceptionFlags& live,
                              Supervisor& supervisor,
                              session::ImagePerceiver& perceiver) {
  // Always from the models the person gave: the directory's own already hold these pictures.
  auto adapted = adaptToCorrections(o.corrections, o.perception.models, o.adapt_into);
  if (!adapted) return adapted.error();
  if (!o.quiet) {
    std::cerr << "  adapted the models to " << adapted->photos
              << (adapted->photos == 1 ? " picture of " : " pictures of ") << o.corrections
              << " in " << o.adapt_into << "; the next pictures are perceived with them\n";
    for (const std::string& color : adapted->new_colors) {
      const vision::Perception* before = perceiver.perception();
      if (before && session::ColorCorrections::isKnownColor(*before, color)) continue;
      std::cerr << "  " << color << " is a color of the models now\n";
    }
    for (const Error& left_out : adapted->photos_left_out) {
      std::cerr << "hybridcat: warning: " << left_out.message << "\n";
    }
  }
  PerceptionFlags adapted_flags = live;
  adapted_flags.models = o.adapt_into;
  if (auto widened = supervisor.widenTo(adapted_flags); !widened) return widened;
  live = std::move(adapted_flags);
  perceiver =
      session::ImagePerceiver([&live] { return live.resolve(); }, supervisor.session().schema());
  return Ok{};
}

int runSession(const SessionOptions& o) {
  for (const auto& [path, option, kind] : {std::tuple{&o.stream, "--stream", PathKind::File},
                                           std::tuple{&o.rewards, "--rewards", PathKind::File},
                                           std::tuple{&o.watch, "--watch", PathKind::Directory}}) {
    if (auto missing = missingPath(*path, option, kind)) return reportError(*missing);
  }
  std::optional<ObjectStream> stream;
  if (!o.stream.empty()) {
    auto read = io::readStreamCsvFile(o.stream);
    if (!read) return reportError(read.error());
    stream = std::move(*read);
  }
  // Before the store: a camera that cannot open must not leave a new, empty store behind.
  std::optional<session::CameraSource> camera;
  if (o.camera >= 0 && o.watch.empty() && !stream) {
    auto device = session::CameraSource::open(o.camera);
    if (!device) return reportError(device.error());
    camera = std::move(*device);
  }
  std::optional<session::ColorCorrections> corrections;
  if (!o.corrections.empty()) {
    auto file = session::ColorCorrections::open(o.corrections);
    if (!file) return reportError(file.error());
    corrections = std::move(*file);
  }
  // --adapt-into DIR: what an earlier session adapted there is perceived with from the start;
  // it adapts again from --models (or the shipped ones), never from itself.
  auto starting = startingPerception(o.perception, o.adapt_into);
  if (!starting) return reportError(starting.error());
  PerceptionFlags live = std::move(*starting);
  auto task = o.store.existingTask(o.kb);
  if (!task) return reportError(task.error());
  bool created = false;
  auto opened = session::Session::openOrCreate(
      o.kb,
      [&]() -> Result<session::NewStore> {
        auto start = o.store.newStore(stream);
        if (!start || stream) return start;  // a stream's values say what its features are
        auto schema = newStoreSchema(live, start->schema);
        if (!schema) return schema.error();
        start->schema = std::move(*schema);
        return start;
      },
      !o.store.learner.overrides.empty(), &created, o.store.wait(), *task);
  if (!opened) return reportError(opened.error());
  if (created && !o.quiet)
    std::cerr << "created " << o.kb << " for " << opened->schema().describe() << '\n';
  if (!o.quiet) reportTask(opened->store());
  if (!stream) {
    if (auto widened = widenStoreToModels(live, *opened, o.quiet); !widened)
      return reportError(widened.error());
  }
  if (stream && (stream->schema != opened->schema() || stream->actions != opened->actions())) {
    return reportError({ErrorCode::InvalidInput,
                        o.stream + ": its features or actions differ from those of " + o.kb});
  }
  const bool interactive = isatty(STDIN_FILENO) != 0 && o.rewards.empty() && !stream;
  Supervisor supervisor(std::move(*opened), interactive, o.quiet);
  if (!o.adapt_into.empty()) supervisor.adaptLive();
  stopOnSignals();
  const Schema schema = supervisor.session().schema();

  if (stream) {
    session::StreamSource source(std::move(*stream), o.stream);
    for (std::size_t i = 0; o.max_objects == 0 || i < o.max_objects; ++i) {
      if (stop_signal != 0) return stopped(supervisor.session());
      auto item = source.next();
      if (!item) return reportError(item.error());
      if (!*item) break;
      const auto& object = **item;
      if (int rc = supervisor.step(object.values, object.source, {}, object.correct_action,
                                   object.request_id);
          rc != kExitOk) {
        return rc;
      }
    }
    if (supervisor.alreadyStored() > 0 && !o.quiet) {
      std::cerr << supervisor.alreadyStored() << " objects of " << o.stream
                << " were stored by an earlier run and were skipped\n";
    }
    return kExitOk;
  }
  std::ifstream reward_file;
  if (!o.rewards.empty()) {
    reward_file.open(o.rewards);
    if (!reward_file) return reportError({ErrorCode::IoError, o.rewards + ": cannot open"});
  }
  std::istream& rewards = o.rewards.empty() ? std::cin : reward_file;
  auto next_reward = [&rewards]() -> std::optional<std::string> {
    std::string line;
    while (std::getline(rewards, line)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
    }
    return std::nullopt;
  };
  session::ImagePerceiver perceiver([&live] { return live.resolve(); }, schema);
  const auto warn = [](const std::string& message) {
    std::cerr << "hybridcat: " << message << '\n';
  };
  // Typed values are read for the store's schema as it is then: a color named in this session
  // widens it.
  auto sources = objectSources(
      o, [&supervisor] { return supervisor.session().schema(); }, interactive, camera);
  if (!sources) return reportError(sources.error());

  std::size_t objects = 0;
  std::size_t current = 0;
  while (current < sources->size() && (o.max_objects == 0 || objects < o.max_objects)) {
    if (stop_signal != 0) return stopped(supervisor.session());
    auto item = (*sources)[current]->next();
    if (stop_signal != 0) return stopped(supervisor.session());  // a read the signal broke off
    // Without a person at the terminal, an object that cannot be used ends the session, as it
    // would a script; the store is untouched either way.
    if (!item) {
      const int rc = reportError(item.error());
      if (!interactive) return rc;
      continue;
    }
    if (!*item) {
      ++current;
      continue;
    }
    const session::SourceItem& object = **item;
    if (object.kind == session::SourceItem::Kind::Command) {
      if (int rc = supervisor.command(object.command); rc != kExitOk) return rc;
      continue;
    }
    // The objects this item gives the learner, each with where it came from: one, or with
    // --all-objects every object of a picture, left to right.
    struct Taken {
      std::vector<double> values;
      std::string source;
      std::optional<vision::Percept> percept;  // for a picture
    };
    std::vector<Taken> taken;
    if (object.kind != session::SourceItem::Kind::Image) {
      taken.push_back({object.values, object.source, std::nullopt});
    } else if (o.all_objects && object.image) {
      auto percepts = perceiver.perceiveAll(object.source, *object.image);
      if (!percepts) {
        const int rc = reportError(percepts.error());
        if (!interactive) return rc;
        continue;
      }
      if (auto shown = showFrameObjects(o, object.source, *object.image, *percepts); !shown) {
        return reportError(shown.error());
      }
      for (std::size_t k = 0; k < percepts->size(); ++k) {
        taken.push_back({(*percepts)[k].featureValues(),
                         object.source + " object " + std::to_string(k + 1) + " of " +
                             std::to_string(percepts->size()),
                         std::move((*percepts)[k])});
      }
    } else {
      auto perceived = object.image ? perceiver.perceive(object.source, *object.image, warn)
                                    : Result<vision::Percept>(object.image.error());
      if (!perceived) {
        const int rc = reportError(perceived.error());
        if (!interactive) return rc;
        continue;
      }
      taken.push_back({perceived->featureValues(), object.source, std::move(*perceived)});
    }
    for (const Taken& one : taken) {
      if (o.max_objects != 0 && objects == o.max_objects) break;
      if (stop_signal != 0) return stopped(supervisor.session());
      ++objects;
      ColorCorrector correct_color;
      std::function<bool(const std::string&)> new_color;
      if (corrections && one.percept && perceiver.perception()) {
        correct_color = [&](const std::string& color) {
          return corrections->add(*object.image, *one.percept, *perceiver.perception(), color,
                                  one.source);
        };
        new_color = [&](const std::string& color) {
          return !session::ColorCorrections::isKnownColor(*perceiver.perception(), color);
        };
      }
      if (int rc = supervisor.step(one.values, one.source, next_reward, object.correct_action, {},
                                   correct_color, new_color);
          rc != kExitOk && !interactive) {
        return rc;
      }
    }
    // After the picture's last object: its other objects were perceived with the models so far.
    if (!o.adapt_into.empty() && supervisor.takeCorrection()) {
      if (auto adapted = adaptSessionPerception(o, live, supervisor, perceiver); !adapted) {
        const int rc = reportError(adapted.error());
        if (!interactive) return rc;
      }
    }
  }
  return kExitOk;
}

}  // namespace

void addSessionCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<SessionOptions>();
  auto* command = app.add_subcommand(
      "session",
      "The supervisor loop: objects in, decisions with their reasons out, rewards back, every "
      "step stored in the knowledge file before it is acknowledged");
  command->add_option("--kb", o->kb, "the knowledge store (SQLite); created if missing")
      ->required();
  command->add_option("--stream", o->stream,
                      "take the objects from this CSV stream and the rewards from its "
                      "correct_action column");
  command->add_option("--rewards", o->rewards,
                      "read the rewards from this file, one per object (objects from stdin)");
  command->add_option("images", o->images,
                      "image files, perceived and shown one after another (rewards from stdin "
                      "or --rewards)");
  command->add_option("--watch", o->watch, "take every new image that appears in this folder");
  command->add_option("--poll", o->poll_seconds, "seconds between looks into the --watch folder")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 60.0));
  command->add_option("--camera", o->camera,
                      "take a frame of camera N (OpenCV index) whenever Enter is pressed");
  command->add_option("--max-objects", o->max_objects, "stop after this many objects (0: no limit)")
      ->capture_default_str();
  addPerceptionFlags(*command, o->perception);
  auto* all_objects = command->add_flag(
      "--all-objects", o->all_objects,
      "take every object of a picture, left to right, one step each (without it: the largest)");
  command
      ->add_option("--figures", o->figures,
                   "with --all-objects: draw each picture's objects numbered in the order they "
                   "are taken, as NAME_objects.png in this directory")
      ->needs(all_objects);
  auto* corrections = command->add_option(
      "--corrections", o->corrections,
      "a labels file (file,color,shape) for the pictures whose color you correct: "
      "type 'color NAME' before the reward, and the object is cut out beside the "
      "file under that color, for hybridcat train --adapt --photos FILE (a color the "
      "models do not know becomes a class of its own)");
  command
      ->add_option("--adapt-into", o->adapt_into,
                   "after each picture whose color you corrected, adapt the models (--models, "
                   "or the shipped ones) to every picture of the --corrections file, as train "
                   "--adapt does, write them into this directory and perceive the next pictures "
                   "with them: a color you named is known at once, and the store widens to it; "
                   "a later session with the same flags starts with them")
      ->needs(corrections);
  addStoreFlags(*command, o->store);
  command->add_flag("--quiet", o->quiet, "print only the stored episodes");
  command->footer(
      "Input, one line per object: the path of an image of it, or its feature values (white "
      "space or commas); then the reward on the next line (+, -, 0, positive, negative, neutral, "
      "good, bad, a number in [-1, 1] such as 0.5 for good but not the best, or the name of "
      "the right action). With --camera an empty line takes a frame. With --corrections, "
      "'color NAME' before the reward keeps the picture's object as of that color. "
      "Commands: undo (take back the last step), show, help, quit.");
  command->callback([o, &runner] { runner = [o] { return runSession(*o); }; });
}

}  // namespace hybridcat::cli
