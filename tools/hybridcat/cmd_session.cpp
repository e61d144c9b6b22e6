// hybridcat session: the supervisor loop. Objects come in (image files, a watched folder, a
// camera, typed or piped feature vectors, or a CSV stream), the learner decides and explains, a
// person (or a file) rewards, and every step is stored before it is acknowledged.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <thread>
#include <tuple>

#include "camera_source.h"
#include "cli_support.h"
#include "commands.h"
#include "hybridcat/core/object_stream.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/io/stream_csv.h"
#include "hybridcat/vision/image_input.h"
#include "learner_flags.h"
#include "perception_flags.h"
#include "task_schema.h"

namespace hybridcat::cli {
namespace {

using namespace knowledge;

struct SessionOptions {
  std::string kb;
  std::string stream;
  std::string rewards;
  std::string task = "sorting";
  LearnerFlags learner;
  std::uint64_t seed = 1;
  bool quiet = false;
  std::vector<std::string> images;
  std::string watch;
  double poll_seconds = 0.5;
  int camera = -1;
  std::size_t max_objects = 0;
  PerceptionFlags perception;
};

bool isImageFile(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::set<std::string> known{".png", ".jpg", ".jpeg", ".bmp", ".ppm",
                                           ".pgm", ".tif", ".tiff", ".webp"};
  return known.count(extension) > 0;
}

// Perception is built only when an image arrives, so vector-only sessions never load models.
class ImagePerceiver {
 public:
  ImagePerceiver(const PerceptionFlags& flags, const Schema& store_schema)
      : flags_(flags), store_schema_(store_schema) {}

  Result<std::vector<double>> features(const std::string& name, const Result<cv::Mat>& image) {
    if (!image) return image.error();
    if (!perception_) {
      auto made = flags_.resolve();
      if (!made) return made.error();
      if (made->schema() != store_schema_) {
        return Error{ErrorCode::InvalidInput,
                     name + ": perception gives " + made->schema().describe() +
                         ", but the store holds " + store_schema_.describe()};
      }
      perception_ = std::make_unique<vision::Perception>(std::move(*made));
    }
    auto percept = perception_->perceive(*image, name);
    if (!percept) return percept.error();
    if (percept->segmentation.competing > 0) {
      std::cerr << "hybridcat: " << name << ": " << percept->segmentation.competing
                << " other object-like region(s) in view; the largest was taken\n";
    }
    return percept->featureValues();
  }

 private:
  PerceptionFlags flags_;
  Schema store_schema_;
  std::unique_ptr<vision::Perception> perception_;
};

// Reads values separated by white space or commas; an error names what is wrong.
Result<std::vector<double>> parseValues(const std::string& line, const Schema& schema) {
  std::string text = line;
  for (char& c : text) {
    if (c == ',' || c == ';') c = ' ';
  }
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      return Error{ErrorCode::InvalidInput,
                   "'" + token + "' is not a number (type " + std::to_string(schema.valueCount()) +
                       " values for " + schema.describe() + ", or undo, show, help, quit)"};
    }
  }
  if (auto status = schema.validateObject(values); !status) return status.error();
  return values;
}

std::string explain(const Decision& d, const Learner& learner) {
  std::ostringstream out;
  out << "category " << d.category << (d.new_category ? " (new)" : "") << " -> "
      << learner.actions().name(d.action) << " by " << toString(d.rule);
  if (d.rule == SelectionRule::Analogy) {
    out << " with category " << d.analogy << " (similarity "
        << formatNumber(d.analogy_similarity, 3) << ")";
  } else if (d.most_similar != kNoCategory) {
    out << "; most similar: category " << d.most_similar << " ("
        << formatNumber(d.most_similar_similarity, 3) << ")";
  }
  return out.str();
}

std::string describeFeatures(const std::vector<double>& values, const Schema& schema) {
  std::ostringstream out;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    out << (f ? "; " : "") << schema.feature(f).name << ":";
    for (std::size_t c = 0; c < schema.width(f); ++c) {
      out << ' ' << schema.feature(f).characteristics[c] << ' '
          << formatNumber(values[schema.offset(f) + c], 2);
    }
  }
  return out.str();
}

std::string describeEvents(std::span<const Event> events) {
  std::string out;
  for (const Event& e : events) {
    std::string text;
    switch (e.kind) {
      case Event::Kind::Split:
        text = "split off into " + std::to_string(e.category) + " from " + std::to_string(e.other);
        break;
      case Event::Kind::Merged:
        text = "merged " + std::to_string(e.other) + " into " + std::to_string(e.category);
        break;
      case Event::Kind::Removed:
        text = "removed " + std::to_string(e.category);
        break;
      case Event::Kind::WeightsAdapted:
        text = "weights adapted (" + std::string(toString(e.cause)) + ")";
        break;
      case Event::Kind::WorldChanged:
        text = "the world changed: experiences forgotten";
        break;
      case Event::Kind::Relearned:
        text = "contradicted again: " + std::to_string(e.category) + " relearns";
        break;
      default:
        continue;
    }
    out += (out.empty() ? "; " : ", ") + text;
  }
  return out;
}

class Session {
 public:
  Session(io::KnowledgeStore store, Learner learner, bool interactive, bool quiet)
      : store_(std::move(store)),
        learner_(std::move(learner)),
        interactive_(interactive),
        quiet_(quiet) {}

  // One object: decide, explain, take the reward from `reward_line`, learn, store.
  int step(const std::vector<double>& values,
           const std::string& source,
           const std::function<std::optional<std::string>()>& reward_line,
           std::optional<ActionId> known_correct) {
    auto decision = learner_.perceive(values);
    if (!decision) return reportError(decision.error());
    if (!quiet_) {
      std::cout << "object " << learner_.step() << " (" << source
                << "): " << describeFeatures(values, learner_.schema()) << "\n  "
                << explain(*decision, learner_) << '\n';
    }
    Reward reward = Reward::Neutral;
    std::optional<ActionId> correct = known_correct;
    if (known_correct) {
      reward = decision->action == *known_correct ? Reward::Positive : Reward::Negative;
    } else {
      while (true) {
        if (interactive_) std::cerr << "  reward (+, -, 0, or the right action)? " << std::flush;
        const auto line = reward_line();
        if (!line) {
          return reportError({ErrorCode::InvalidInput, "input ended before the reward of object " +
                                                           std::to_string(learner_.step()) +
                                                           "; it was not stored"});
        }
        std::istringstream words(*line);
        std::string word;
        words >> word;
        if (auto parsed = parseReward(word)) {
          reward = *parsed;
          break;
        }
        if (auto action = learner_.actions().find(word)) {
          correct = *action;
          reward = decision->action == *action ? Reward::Positive : Reward::Negative;
          break;
        }
        const Error error{ErrorCode::InvalidInput,
                          "unknown reward '" + word + "' (use +, -, 0 or an action: " +
                              [&] {
                                std::string names;
                                for (const auto& n : learner_.actions().names()) {
                                  names += (names.empty() ? "" : ", ") + n;
                                }
                                return names;
                              }() +
                              ")"};
        if (!interactive_) return reportError(error);
        std::cerr << "hybridcat: " << error.message << '\n';
      }
    }
    auto summary = learner_.reward(*decision, reward);
    if (!summary) return reportError(summary.error());
    io::Episode episode;
    episode.source = source;
    episode.features = values;
    episode.decision = *decision;
    episode.performed = decision->action;
    episode.reward = reward;
    episode.events.assign(learner_.lastEvents().begin(), learner_.lastEvents().end());
    episode.correct_action = correct;
    if (auto status = store_.recordStep(learner_, episode); !status) {
      // The step did not happen: go back to what the store holds.
      if (auto stored = store_.learner()) learner_ = std::move(*stored);
      return reportError(status.error());
    }
    // Printed only now: a line on stdout is an acknowledged, stored episode.
    std::cout << "stored episode " << episode.id << ": " << source << " -> "
              << learner_.actions().name(decision->action) << " (" << toString(decision->rule)
              << "), " << toString(reward) << describeEvents(learner_.lastEvents()) << std::endl;
    return kExitOk;
  }

  const Schema& schema() const { return learner_.schema(); }

  int command(const std::string& word) {
    if (word == "undo") {
      auto undone = store_.undoLast();
      if (!undone) return reportError(undone.error());
      learner_ = std::move(*undone);
      std::cout << "undid the last episode; " << store_.episodeCount() << " remain" << std::endl;
    } else if (word == "show") {
      std::cout << learner_.categoryCount() << " categories; weights";
      for (double w : learner_.weights()) std::cout << ' ' << formatNumber(w, 3);
      std::cout << " (hybridcat kb --kb " << store_.path() << " show for more)" << std::endl;
    } else if (word == "help") {
      std::cout << "type " << learner_.schema().valueCount() << " values ("
                << learner_.schema().describe()
                << "), then the reward: + - 0, a word, or the right action; commands: undo, "
                   "show, help, quit\n";
    }
    return kExitOk;
  }

 private:
  io::KnowledgeStore store_;
  Learner learner_;
  bool interactive_;
  bool quiet_;
};

int runSession(const SessionOptions& o) {
  std::optional<ObjectStream> stream;
  if (!o.stream.empty()) {
    auto read = io::readStreamCsvFile(o.stream);
    if (!read) return reportError(read.error());
    stream = std::move(*read);
  }
  std::optional<io::KnowledgeStore> store;
  if (access(o.kb.c_str(), F_OK) == 0) {
    if (!o.learner.overrides.empty()) {
      return reportError({ErrorCode::InvalidArgument,
                          o.kb + " exists: its options are fixed; use hybridcat replay to try "
                                 "others"});
    }
    auto opened = io::KnowledgeStore::open(o.kb);
    if (!opened) return reportError(opened.error());
    store = std::move(*opened);
  } else {
    auto options = o.learner.resolve();
    if (!options) return reportError(options.error());
    Schema schema = Schema::sortingScenario();
    ActionSet actions = ActionSet::sortingScenario();
    if (stream) {
      schema = stream->schema;
      actions = stream->actions;
    } else {
      auto task = taskSchema(o.task);
      if (!task) return reportError(task.error());
      std::tie(schema, actions) = *task;
    }
    auto learner = Learner::create(schema, actions, *options, o.seed);
    if (!learner) return reportError(learner.error());
    auto created = io::KnowledgeStore::create(o.kb, learner->state());
    if (!created) return reportError(created.error());
    store = std::move(*created);
    if (!o.quiet) std::cerr << "created " << o.kb << " for " << schema.describe() << '\n';
  }
  auto learner = store->learner();
  if (!learner) return reportError(learner.error());
  if (stream && (stream->schema != learner->schema() || stream->actions != learner->actions())) {
    return reportError({ErrorCode::InvalidInput,
                        o.stream + ": its features or actions differ from those of " + o.kb});
  }
  const bool interactive = isatty(STDIN_FILENO) != 0 && o.rewards.empty() && !stream;
  Session session(std::move(*store), std::move(*learner), interactive, o.quiet);

  if (stream) {
    for (std::size_t i = 0; i < stream->items.size(); ++i) {
      if (o.max_objects > 0 && i >= o.max_objects) break;
      const auto& item = stream->items[i];
      const std::string source =
          o.stream + ":" + std::to_string(i + 1) + (item.type.empty() ? "" : " " + item.type);
      if (int rc = session.step(item.values, source, {}, item.correct_action); rc != kExitOk) {
        return rc;
      }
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
  ImagePerceiver perceiver(o.perception, session.schema());
  std::size_t objects = 0;
  const auto done = [&] { return o.max_objects > 0 && objects >= o.max_objects; };
  // One image object. A picture perception cannot use is reported; without a person at the
  // terminal it ends the session, as a malformed vector does. The store is untouched either way.
  const auto image_step = [&](const std::string& name, const Result<cv::Mat>& image) -> int {
    auto values = perceiver.features(name, image);
    if (!values) {
      const int rc = reportError(values.error());
      return interactive ? kExitOk : rc;
    }
    ++objects;
    const int rc = session.step(*values, name, next_reward, std::nullopt);
    return interactive ? kExitOk : rc;
  };

  for (const std::string& file : o.images) {
    if (done()) return kExitOk;
    if (int rc = image_step(file, vision::loadColorImage(file)); rc != kExitOk) return rc;
  }

  if (!o.watch.empty()) {
    // Files already in the folder are old pictures; only new ones are objects. A file is taken
    // once its size has stayed the same for one poll, so a copy in progress is not read.
    std::set<std::string> taken;
    std::map<std::string, std::uintmax_t> pending;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(o.watch, ec)) {
      taken.insert(entry.path().string());
    }
    if (ec) return reportError({ErrorCode::IoError, o.watch + ": cannot watch: " + ec.message()});
    if (!o.quiet) std::cerr << "watching " << o.watch << " for new images\n";
    while (!done()) {
      std::vector<std::string> ready;
      for (const auto& entry : std::filesystem::directory_iterator(o.watch, ec)) {
        const std::string path = entry.path().string();
        if (taken.count(path) || !entry.is_regular_file(ec) || !isImageFile(entry.path())) continue;
        const std::uintmax_t size = entry.file_size(ec);
        auto it = pending.find(path);
        if (it != pending.end() && it->second == size && size > 0) {
          ready.push_back(path);
        } else {
          pending[path] = size;
        }
      }
      std::sort(ready.begin(), ready.end());
      for (const std::string& path : ready) {
        taken.insert(path);
        pending.erase(path);
        if (int rc = image_step(path, vision::loadColorImage(path)); rc != kExitOk) return rc;
        if (done()) return kExitOk;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_seconds));
    }
    return kExitOk;
  }

  std::optional<CameraSource> camera;
  if (o.camera >= 0) {
    auto opened = CameraSource::open(o.camera);
    if (!opened) return reportError(opened.error());
    camera = std::move(*opened);
  }
  std::size_t frames = 0;
  std::string line;
  std::size_t line_number = 0;
  while (!done()) {
    if (interactive) {
      std::cerr << (camera ? "object (Enter: take a camera frame)? " : "object? ") << std::flush;
    }
    if (!std::getline(std::cin, line)) break;
    ++line_number;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) {
      if (!camera) continue;
      const std::string name =
          "camera" + std::to_string(o.camera) + " frame " + std::to_string(++frames);
      if (int rc = image_step(name, camera->grab()); rc != kExitOk) return rc;
      continue;
    }
    if (first[0] == '#') continue;
    if (first == "quit" || first == "exit") break;
    if (first == "undo" || first == "show" || first == "help") {
      if (int rc = session.command(first); rc != kExitOk) return rc;
      continue;
    }
    // A line naming an image file is a picture of the object.
    std::string path = line;
    path.erase(0, path.find_first_not_of(" \t"));
    path.erase(path.find_last_not_of(" \t\r") + 1);
    std::error_code ec;
    if (isImageFile(path) || std::filesystem::is_regular_file(path, ec)) {
      if (int rc = image_step(path, vision::loadColorImage(path)); rc != kExitOk) return rc;
      continue;
    }
    auto values = parseValues(line, session.schema());
    if (!values) {
      const Error error{values.error().code, "input line " + std::to_string(line_number) + ": " +
                                                 values.error().message};
      if (!interactive) return reportError(error);
      std::cerr << "hybridcat: " << error.message << '\n';
      continue;
    }
    const std::string source = "stdin:" + std::to_string(line_number);
    ++objects;
    if (int rc = session.step(*values, source, next_reward, std::nullopt); rc != kExitOk) {
      if (!interactive) return rc;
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
  command
      ->add_option("--stream", o->stream,
                   "take the objects from this CSV stream and the rewards from its "
                   "correct_action column")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--rewards", o->rewards,
                   "read the rewards from this file, one per object (objects from stdin)")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--task", o->task,
                   "features and actions of a new store: sorting or wcst (a --stream "
                   "defines its own)")
      ->capture_default_str();
  command->add_option("--seed", o->seed, "seed of a new store's learner")->capture_default_str();
  command->add_option("images", o->images,
                      "image files, perceived and shown one after another (rewards from stdin "
                      "or --rewards)");
  command->add_option("--watch", o->watch, "take every new image that appears in this folder")
      ->check(CLI::ExistingDirectory);
  command->add_option("--poll", o->poll_seconds, "seconds between looks into the --watch folder")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 60.0));
  command->add_option("--camera", o->camera,
                      "take a frame of camera N (OpenCV index) whenever Enter is pressed");
  command->add_option("--max-objects", o->max_objects, "stop after this many objects (0: no limit)")
      ->capture_default_str();
  addPerceptionFlags(*command, o->perception);
  addLearnerFlags(*command, o->learner);
  command->add_flag("--quiet", o->quiet, "print only the stored episodes");
  command->footer(
      "Input, one line per object: the path of an image of it, or its feature values (white "
      "space or commas); then the reward on the next line (+, -, 0, positive, negative, neutral, "
      "good, bad, or the name of the right action). With --camera an empty line takes a frame. "
      "Commands: undo (take back the last step), show, help, quit.");
  command->callback([o, &runner] { runner = [o] { return runSession(*o); }; });
}

}  // namespace hybridcat::cli
