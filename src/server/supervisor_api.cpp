#include "hybridcat/server/supervisor_api.h"

#include <algorithm>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>

#include "hybridcat/core/content_hash.h"
#include "hybridcat/core/format.h"
#include "hybridcat/io/graph_drawing.h"
#include "hybridcat/io/knowledge_dot.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/knowledge/weights.h"
#include "hybridcat/session/describe.h"
#include "hybridcat/vision/debug_figures.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/percept_json.h"

namespace hybridcat::server {
namespace {

using nlohmann::json;

Reply failure(int status, const std::string& message) { return {status, {{"error", message}}}; }

// Bad input is the client's fault (400), a picture without an object cannot be processed
// (422), a store that cannot be written is the server's (500).
Reply failure(const Error& error) {
  switch (error.code) {
    case ErrorCode::InvalidArgument:
    case ErrorCode::InvalidInput:
    case ErrorCode::ParseError:
      return failure(400, error.message);
    case ErrorCode::NoObject:
      return failure(422, error.message);
    case ErrorCode::Unsupported:
      return failure(415, error.message);
    case ErrorCode::IoError:
      break;
  }
  return failure(500, error.message);
}

std::string randomRunId() {
  std::random_device device;
  std::uniform_int_distribution<std::uint32_t> digits(0, 0xffffff);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id;
  for (std::uint32_t v = digits(device), i = 0; i < 6; ++i, v >>= 4) id += kHex[v & 15];
  return id;
}

std::string encodePng(const cv::Mat& image, int width) {
  cv::Mat scaled = image;
  if (image.cols > width) {
    cv::resize(image, scaled, cv::Size(width, image.rows * width / image.cols), 0, 0,
               cv::INTER_AREA);
  }
  std::vector<unsigned char> png;
  cv::imencode(".png", scaled, png);
  return {png.begin(), png.end()};
}

// {"color": [...], "shape": [...]} in schema order; every feature, and nothing else.
Result<std::vector<double>> valuesByFeature(const json& features, const Schema& schema) {
  if (!features.is_object()) {
    return Error{ErrorCode::InvalidInput,
                 "\"features\" must be an object of feature name to values"};
  }
  std::vector<double> values;
  for (const Feature& feature : schema.features()) {
    const auto it = features.find(feature.name);
    if (it == features.end()) {
      return Error{ErrorCode::InvalidInput, "\"features\" lacks feature '" + feature.name + "'"};
    }
    if (!it->is_array() || it->size() != feature.characteristics.size()) {
      return Error{ErrorCode::InvalidInput, "feature '" + feature.name + "' needs " +
                                                std::to_string(feature.characteristics.size()) +
                                                " numbers"};
    }
    for (const json& v : *it) {
      if (!v.is_number()) {
        return Error{ErrorCode::InvalidInput, "feature '" + feature.name + "' holds a non-number"};
      }
      values.push_back(v.get<double>());
    }
  }
  for (const auto& [name, unused] : features.items()) {
    if (!schema.findFeature(name)) {
      return Error{ErrorCode::InvalidInput,
                   "unknown feature '" + name + "'; the store's are " + schema.describe()};
    }
  }
  return values;
}

// A sender's name for its request: printable, at most 128 characters.
Status checkRequestId(const std::string& id) {
  const bool printable = std::all_of(
      id.begin(), id.end(), [](char c) { return static_cast<unsigned char>(c) >= 32 && c != 127; });
  if (id.empty() || id.size() > 128 || !printable) {
    return Error{ErrorCode::InvalidInput,
                 "a request id is 1 to 128 printable characters, not '" + id.substr(0, 40) + "'"};
  }
  return Ok{};
}

Result<std::vector<double>> valuesOf(const json& body, const Schema& schema) {
  if (!body.is_object()) return Error{ErrorCode::InvalidInput, "the body must be a JSON object"};
  if (body.contains("features")) return valuesByFeature(body["features"], schema);
  const auto it = body.find("values");
  if (it == body.end() || !it->is_array()) {
    return Error{ErrorCode::InvalidInput,
                 "give \"values\" (an array of " + std::to_string(schema.valueCount()) +
                     " numbers) or \"features\" (an object by feature name)"};
  }
  std::vector<double> values;
  for (const json& v : *it) {
    if (!v.is_number()) return Error{ErrorCode::InvalidInput, "\"values\" holds a non-number"};
    values.push_back(v.get<double>());
  }
  return values;
}

}  // namespace

SupervisorApi::SupervisorApi(session::Session session,
                             session::ImagePerceiver::Factory perception,
                             ApiOptions options)
    : session_(std::move(session)),
      perceiver_(std::move(perception), session_.schema()),
      options_(std::move(options)),
      run_id_(randomRunId()) {}

Result<std::unique_ptr<SupervisorApi>> SupervisorApi::create(
    session::Session session, session::ImagePerceiver::Factory perception, ApiOptions options) {
  if (options.figure_width < 16) {
    return Error{ErrorCode::InvalidArgument, "figure width must be at least 16 pixels"};
  }
  std::optional<session::ColorCorrections> corrections;
  if (!options.corrections.empty()) {
    auto opened = session::ColorCorrections::open(options.corrections);
    if (!opened) return opened.error();
    corrections = std::move(*opened);
  }
  std::unique_ptr<SupervisorApi> api(
      new SupervisorApi(std::move(session), std::move(perception), std::move(options)));
  if (auto status = api->loadWeightHistory(); !status) return status.error();
  api->corrections_ = std::move(corrections);
  return api;
}

// The weights after each episode are not stored; the learner is deterministic, so replaying
// the log from its base gives them.
Status SupervisorApi::loadWeightHistory() {
  const io::KnowledgeStore& store = session_.store();
  auto learner = knowledge::Learner::fromState(store.baseState());
  if (!learner) return learner.error();
  auto episodes = store.episodes();
  if (!episodes) return episodes.error();
  for (io::Episode& episode : *episodes) {
    if (episode.id <= store.baseEpisode()) continue;
    if (auto replayed = io::replayEpisodes(*learner, {episode}); !replayed) {
      return replayed.error();
    }
    weight_history_.push_back(
        {{"episode", episode.id},
         {"weights", io::weightsToJson(learner->weights(), session_.schema())}});
  }
  for (const io::Episode& episode : *episodes) noteFaded(episode);
  return Ok{};
}

void SupervisorApi::noteFaded(const io::Episode& episode) {
  for (const knowledge::Event& event : episode.events) {
    if (event.kind != knowledge::Event::Kind::Faded) continue;
    faded_.push_back(
        {episode.id, {event.category, static_cast<std::int64_t>(event.amount), event.step}});
  }
}

Reply SupervisorApi::presentValues(const json& body) {
  std::lock_guard lock(mutex_);
  auto values = valuesOf(body, session_.schema());
  if (!values) return failure(values.error());
  std::string source = "api";
  if (body.contains("source")) {
    if (!body["source"].is_string()) return failure(400, "\"source\" must be a string");
    source = body["source"].get<std::string>();
  }
  std::string request_id;
  if (body.contains("request_id")) {
    if (!body["request_id"].is_string()) return failure(400, "\"request_id\" must be a string");
    request_id = body["request_id"].get<std::string>();
    if (auto status = checkRequestId(request_id); !status) return failure(status.error());
    if (auto seen = seenBefore(request_id)) return *seen;
  }
  return present(std::move(*values), source, request_id, std::nullopt, std::nullopt);
}

Reply SupervisorApi::presentEncodedImage(std::string_view bytes,
                                         const std::string& name,
                                         const std::string& request_id) {
  if (!request_id.empty()) {
    if (auto status = checkRequestId(request_id); !status) return failure(status.error());
    std::lock_guard lock(mutex_);
    if (auto seen = seenBefore(request_id)) return *seen;
  }
  if (bytes.empty()) return failure(400, name + ": the upload is empty");
  if (auto checked = vision::checkEncodedImage(bytes, name); !checked) {
    if (checked.error().code == ErrorCode::ParseError) {
      return failure(415,
                     name + ": not a picture (PNG, JPEG, BMP, TIFF, WebP, PNM) that can be read");
    }
    return failure(413, checked.error().message);  // a header declaring a gigantic picture
  }
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U,
                       const_cast<char*>(bytes.data()));  // read only
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty())
    return failure(415, name + ": not a picture (PNG, JPEG, ...) that can be read");
  // The log names the upload by its bytes too: which picture an episode saw, whatever its name.
  return presentImage(image, name + " (" + contentHash(bytes) + ")", request_id);
}

Reply SupervisorApi::presentImage(const cv::Mat& picture,
                                  const std::string& name,
                                  const std::string& request_id) {
  if (!request_id.empty()) {
    if (auto status = checkRequestId(request_id); !status) return failure(status.error());
  }
  auto image = vision::checkedColorImage(picture, name);
  if (!image) return failure(image.error());
  std::lock_guard lock(mutex_);
  if (!request_id.empty()) {
    if (auto seen = seenBefore(request_id)) return *seen;
  }
  if (session_.pending()) {
    return failure(409, "decision " + pending_id_ + " is pending: answer or discard it first");
  }
  if (options_.all_objects) return presentScene(*image, name, request_id);
  std::vector<std::string> warnings;
  auto percept = perceiver_.perceive(
      name, *image, [&](const std::string& message) { warnings.push_back(message); });
  if (!percept) return failure(percept.error());
  json seen = vision::perceptToJson(*percept, session_.schema());
  seen["warnings"] = warnings;
  return presentObject(*image, {std::move(*percept), name, request_id, nullptr}, std::move(seen),
                       {});
}

Reply SupervisorApi::presentScene(const cv::Mat& image,
                                  const std::string& name,
                                  const std::string& request_id) {
  auto percepts = perceiver_.perceiveAll(name, image);
  if (!percepts) return failure(percepts.error());
  Scene scene{image, {}, {}};
  for (const vision::Percept& percept : *percepts) scene.outlines.push_back(percept.segmentation);
  const std::size_t count = percepts->size();
  json stored = json::array();
  for (std::size_t k = 0; k < count; ++k) {
    const std::string number = std::to_string(k + 1);
    PictureObject object{std::move((*percepts)[k]),
                         name + " object " + number + " of " + std::to_string(count),
                         request_id.empty() ? "" : request_id + "#" + number,
                         {{"object", k + 1}, {"objects", count}}};
    // Sent again (after a restart): what is stored is not shown twice.
    if (!object.request_id.empty()) {
      auto episode = session_.store().episodeForRequest(object.request_id);
      if (!episode) return failure(episode.error());
      if (*episode) {
        stored.push_back(io::episodeToJson(**episode, session_.actions()));
        continue;
      }
    }
    scene.waiting.push_back(std::move(object));
  }
  if (scene.waiting.empty()) {
    return Reply{200, {{"episode", stored.back()}, {"episodes", stored}, {"already_stored", true}}};
  }
  scene_ = std::move(scene);
  return presentNextOfScene();
}

Reply SupervisorApi::presentNextOfScene() {
  PictureObject object = std::move(scene_->waiting.front());
  scene_->waiting.pop_front();
  const cv::Mat image = scene_->image;
  // Every object numbered, the one shown now marked.
  std::vector<std::string> captions(scene_->outlines.size());
  captions.at(object.scene["object"].get<std::size_t>() - 1) = "now";
  std::vector<std::pair<std::string, std::string>> scene_figure = {
      {"scene", encodePng(vision::drawSceneFigure(image, scene_->outlines, captions),
                          options_.figure_width)}};
  if (scene_->waiting.empty()) scene_.reset();
  json seen = vision::perceptToJson(object.percept, session_.schema());
  seen["warnings"] = json::array();
  Reply shown = presentObject(image, std::move(object), std::move(seen), std::move(scene_figure));
  if (shown.status >= 300) scene_.reset();  // the rest of a picture that failed is dropped
  return shown;
}

Reply SupervisorApi::presentObject(const cv::Mat& image,
                                   PictureObject object,
                                   json percept,
                                   std::vector<std::pair<std::string, std::string>> extra_figures) {
  if (object.percept.segmentation.solidity < vision::kSeveralObjectsSolidity) {
    percept["warnings"].push_back("its outline is far from convex (solidity " +
                                  formatNumber(object.percept.segmentation.solidity, 2) +
                                  "): possibly several touching objects, or one partly hidden");
  }
  const vision::DebugFigures drawn = vision::drawDebugFigures(image, object.percept.segmentation);
  Figures figures;
  figures.png = {{"photo", encodePng(image, options_.figure_width)},
                 {"silhouette", encodePng(drawn.silhouette, options_.figure_width)},
                 {"quarters", encodePng(drawn.quarters, options_.figure_width)},
                 {"shape", encodePng(drawn.shape, options_.figure_width)}};
  // An overview of several objects comes first: it says which object the others show.
  figures.png.insert(figures.png.begin(), std::make_move_iterator(extra_figures.begin()),
                     std::make_move_iterator(extra_figures.end()));
  std::vector<double> values = object.percept.featureValues();
  const std::string source = object.source;
  const std::string request_id = object.request_id;
  picture_ = PendingPicture{{}, image, std::move(object), {}, {}};
  Reply shown =
      present(std::move(values), source, request_id, std::move(percept), std::move(figures));
  if (shown.status < 300) {
    picture_->id = pending_id_;
    shown.body = pendingJson();  // now with what the picture adds
  } else {
    picture_.reset();
  }
  return shown;
}

// A request of a name already seen: the pending decision it made, or the episode stored for it.
std::optional<Reply> SupervisorApi::seenBefore(const std::string& request_id) const {
  const auto& pending = session_.pending();
  if (pending &&
      (pending->request_id == request_id || pending->request_id.starts_with(request_id + "#"))) {
    return Reply{200, pendingJson()};
  }
  auto stored = session_.store().episodeForRequest(request_id);
  if (!stored) return failure(stored.error());
  if (!*stored) return std::nullopt;
  return Reply{
      200,
      {{"episode", io::episodeToJson(**stored, session_.actions())}, {"already_stored", true}}};
}

Reply SupervisorApi::present(std::vector<double> values,
                             const std::string& source,
                             const std::string& request_id,
                             std::optional<json> percept,
                             std::optional<Figures> figures) {
  if (session_.pending()) {
    return failure(409, "decision " + pending_id_ + " is pending: answer or discard it first");
  }
  auto pending = session_.present(values, source, request_id);
  if (!pending) return failure(pending.error());
  pending_id_ = run_id_ + "-" + std::to_string(++decisions_);
  pending_percept_ = std::move(percept);
  figures_ = std::move(figures);
  if (figures_) figures_->id = pending_id_;
  ++version_;
  publish("decision");
  return {201, pendingJson()};
}

json SupervisorApi::pendingJson() const {
  const auto& pending = session_.pending();
  if (!pending) return nullptr;
  json out = {{"id", pending_id_},
              {"source", pending->source},
              {"request_id", pending->request_id},
              {"values", pending->values},
              {"decision", io::decisionToJson(pending->decision, session_.actions())},
              {"explanation", session::explainDecision(pending->decision, session_.actions())},
              {"features", session::describeFeatures(pending->values, session_.schema())}};
  if (pending_percept_) out["percept"] = *pending_percept_;
  if (picture_ && picture_->id == pending_id_) {
    if (!picture_->object.scene.is_null()) {
      out["scene"] = picture_->object.scene;
      out["scene"]["waiting"] = scene_ ? scene_->waiting.size() : 0;
    }
    if (corrections_ && perceiver_.perception()) {
      out["colors"] = perceiver_.perception()->channels().at(0).classifier.labels();
      if (!picture_->corrected_color.empty()) out["corrected_color"] = picture_->corrected_color;
    }
  }
  json figures = json::array();
  if (figures_ && figures_->id == pending_id_) {
    for (const auto& [name, unused] : figures_->png) figures.push_back(name);
  }
  out["figures"] = figures;
  return out;
}

void SupervisorApi::attachCamera(std::unique_ptr<session::ObjectSource> camera) {
  std::lock_guard lock(camera_mutex_);
  camera_ = std::move(camera);
}

Reply SupervisorApi::takeFrame() {
  std::lock_guard lock(camera_mutex_);
  if (!camera_) return failure(404, "this server has no camera (start it with --camera N)");
  auto frame = camera_->next();
  if (!frame) return failure(frame.error());
  if (!*frame || (*frame)->kind != session::SourceItem::Kind::Image) {
    return failure(500, "the camera gave no frame");
  }
  if (!(*frame)->image) return failure((*frame)->image.error());
  return presentImage(*(*frame)->image, (*frame)->source);
}

Reply SupervisorApi::reward(const std::string& id, const json& body) {
  std::lock_guard lock(mutex_);
  if (!session_.pending() || id != pending_id_) {
    return failure(409, "decision " + id +
                            " is not pending (already answered, discarded, or made before the "
                            "server restarted)");
  }
  if (!body.is_object()) return failure(400, "the body must be a JSON object");
  const knowledge::Decision& decision = session_.pending()->decision;
  session::Feedback feedback;
  if (const auto it = body.find("correct_action"); it != body.end()) {
    if (!it->is_string()) return failure(400, "\"correct_action\" must be an action's name");
    auto action = session_.actions().lookup(it->get<std::string>());
    if (!action) return failure(action.error());
    feedback = session::feedbackFromCorrect(decision, *action);
  } else if (const auto word = body.find("reward"); word != body.end() && word->is_string()) {
    auto parsed = session::parseFeedback(word->get<std::string>(), decision, session_.actions());
    if (!parsed) return failure(parsed.error());
    feedback = *parsed;
  } else if (word != body.end() && word->is_number()) {
    const double value = word->get<double>();
    if (!(value >= -1.0 && value <= 1.0)) {
      return failure(400, "\"reward\" " + word->dump() + " is outside [-1, 1]");
    }
    feedback.reward = value;
  } else {
    return failure(400,
                   "give \"reward\" (+, -, 0, a word, a number in [-1, 1], or the right "
                   "action's name) or \"correct_action\"");
  }
  auto episode = session_.answer(feedback);
  ++version_;
  if (!episode) {
    pending_id_.clear();
    scene_.reset();
    publish("discard");
    idle_.notify_all();
    return failure(episode.error());
  }
  const json weights = io::weightsToJson(session_.learner().weights(), session_.schema());
  weight_history_.push_back({{"episode", episode->id}, {"weights", weights}});
  noteFaded(*episode);
  pending_id_.clear();
  publish("episode");
  json out = {{"episode", io::episodeToJson(*episode, session_.actions())},
              {"events", session::describeEvents(episode->events)},
              {"weights", weights}};
  // The rest of a picture was perceived with the models so far: they change after it.
  if (!scene_ && corrected_since_adaptation_ && options_.adapt) out["adapted"] = adaptPerception();
  if (scene_) out["next"] = presentNextOfScene().body;
  idle_.notify_all();
  return {200, out};
}

json SupervisorApi::adaptPerception() {
  corrected_since_adaptation_ = false;
  auto adapted = options_.adapt();
  if (!adapted) return {{"error", adapted.error().message}};
  auto perception = adapted->perception();
  if (!perception) return {{"error", perception.error().message}};
  const Schema& wider = perception->schema();
  if (wider != session_.schema() && session_.schema().positionsIn(wider)) {
    if (auto widened = session_.widenSchema(wider); !widened) {
      return {{"error", widened.error().message}};
    }
  }
  perceiver_ = session::ImagePerceiver(std::move(adapted->perception), session_.schema());
  publish("adapted");
  return {{"pictures", adapted->pictures},
          {"new_colors", adapted->new_colors},
          {"features", session_.schema().describe()}};
}

Reply SupervisorApi::discard(const std::string& id) {
  std::lock_guard lock(mutex_);
  if (!session_.pending() || id != pending_id_) {
    return failure(409, "decision " + id + " is not pending");
  }
  if (auto status = session_.discard(); !status) return failure(status.error());
  pending_id_.clear();
  ++version_;
  publish("discard");
  json out = {{"discarded", id}};
  if (scene_) out["next"] = presentNextOfScene().body;
  idle_.notify_all();
  return {200, out};
}

Reply SupervisorApi::undo() {
  std::lock_guard lock(mutex_);
  if (session_.store().episodeCount() == 0) return failure(409, "there is no step to undo");
  const bool had_pending = session_.pending().has_value();
  auto remaining = session_.undo();
  if (had_pending) pending_id_.clear();
  scene_.reset();
  ++version_;
  if (!remaining) {
    publish("discard");
    return failure(remaining.error().code == ErrorCode::InvalidInput ? 409 : 500,
                   remaining.error().message);
  }
  while (!weight_history_.empty() &&
         weight_history_.back()["episode"].get<std::int64_t>() > *remaining) {
    weight_history_.pop_back();
  }
  while (!faded_.empty() && faded_.back().first > *remaining) faded_.pop_back();
  publish("undo");
  idle_.notify_all();
  return {200, {{"episodes", *remaining}}};
}

Reply SupervisorApi::correctColor(const std::string& id, const json& body) {
  std::lock_guard lock(mutex_);
  if (!corrections_) {
    return failure(404,
                   "this server keeps no color corrections (start it with --corrections "
                   "FILE.csv)");
  }
  if (!session_.pending() || id != pending_id_) {
    return failure(409, "decision " + id + " is not pending");
  }
  if (!picture_ || picture_->id != id || !perceiver_.perception()) {
    return failure(409, "decision " + id + " was given as feature values: it has no picture");
  }
  const auto color = body.is_object() ? body.find("color") : body.end();
  if (!body.is_object() || color == body.end() || !color->is_string()) {
    return failure(400, "give \"color\": the name of the object's right color");
  }
  const std::string name = color->get<std::string>();
  const std::string& source = picture_->object.source;
  if (picture_->corrected_picture.empty()) {
    auto kept = corrections_->add(picture_->image, picture_->object.percept,
                                  *perceiver_.perception(), name, source);
    if (!kept) return failure(kept.error());
    picture_->corrected_picture = *kept;
  } else if (name != picture_->corrected_color) {
    if (auto relabelled = corrections_->relabel(picture_->corrected_picture, name, source);
        !relabelled) {
      return failure(relabelled.error());
    }
  }
  picture_->corrected_color = name;
  corrected_since_adaptation_ = true;
  publish("correction");
  return {200,
          {{"id", id},
           {"color", name},
           {"picture", picture_->corrected_picture},
           {"labels", corrections_->path().string()},
           {"new", !session::ColorCorrections::isKnownColor(*perceiver_.perception(), name)}}};
}

Reply SupervisorApi::state() const {
  std::lock_guard lock(mutex_);
  const knowledge::Learner& learner = session_.learner();
  json features = json::array();
  for (const Feature& f : session_.schema().features()) {
    features.push_back({{"name", f.name}, {"characteristics", f.characteristics}});
  }
  json out = {{"pending", pendingJson()},
              {"task", session_.store().task()},
              {"episodes", session_.store().episodeCount()},
              {"categories", learner.categoryCount()},
              {"weights", io::weightsToJson(learner.weights(), session_.schema())},
              {"actions", session_.actions().names()},
              {"features", features},
              {"camera", camera_ != nullptr},
              {"all_objects", options_.all_objects},
              {"corrections", corrections_ ? json(corrections_->path().string()) : json(nullptr)},
              {"adapts", corrections_ && options_.adapt},
              {"version", version_}};
  return {200, out};
}

Reply SupervisorApi::knowledge() const {
  std::lock_guard lock(mutex_);
  return {200, io::knowledgeDocument(session_.learner(), session_.store().episodeCount())};
}

Reply SupervisorApi::history() const {
  std::lock_guard lock(mutex_);
  auto episodes = session_.store().episodes();
  if (!episodes) return failure(episodes.error());
  json list = json::array();
  for (const io::Episode& e : *episodes) list.push_back(io::episodeToJson(e, session_.actions()));
  return {200, {{"episodes", list}, {"weights", weight_history_}}};
}

Result<std::string> SupervisorApi::graphSvg() {
  std::lock_guard lock(mutex_);
  if (graph_version_ != version_) {
    std::vector<io::FadedCategory> faded;
    for (const auto& [episode, gone] : faded_) faded.push_back(gone);
    // Titled with its task where the file holds several, as `kb graph` draws it.
    auto tasks = session_.store().tasks();
    if (!tasks) return tasks.error();
    const std::string title = tasks->size() > 1 ? "task " + session_.store().task() : std::string();
    auto drawn = io::drawDot(
        io::knowledgeDot(session_.learner(), options_.graph_min_similarity, faded, title), "svg");
    if (!drawn) return drawn.error();
    graph_svg_ = std::move(*drawn);
    graph_version_ = version_;
  }
  return graph_svg_;
}

std::optional<std::string> SupervisorApi::figurePng(const std::string& id,
                                                    std::string_view figure) const {
  std::lock_guard lock(mutex_);
  if (!figures_ || figures_->id != id) return std::nullopt;
  for (const auto& [name, png] : figures_->png) {
    if (name == figure) return png;
  }
  return std::nullopt;
}

bool SupervisorApi::waitUntilIdle(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, timeout, [&] { return !session_.pending().has_value(); });
}

void SupervisorApi::publish(std::string_view kind) {
  events_.publish(
      json{{"kind", kind}, {"version", version_}, {"episodes", session_.store().episodeCount()}}
          .dump());
}

}  // namespace hybridcat::server
