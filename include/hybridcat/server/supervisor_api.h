#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/io/knowledge_dot.h"
#include "hybridcat/server/event_hub.h"
#include "hybridcat/session/color_corrections.h"
#include "hybridcat/session/image_perceiver.h"
#include "hybridcat/session/object_source.h"
#include "hybridcat/session/session.h"

namespace hybridcat::server {

/// An answer of the API: an HTTP status and a JSON body ({"error": "..."} when it failed).
struct Reply {
  int status = 200;
  nlohmann::json body;
};

/// What adapting perception to the kept color corrections gave (`serve --adapt-into`).
struct AdaptedPerception {
  session::ImagePerceiver::Factory perception;  ///< builds the adapted perception
  std::size_t pictures = 0;                     ///< the corrected pictures it learnt from
  std::vector<std::string> new_colors;          ///< colors it knows that the models did not
};

struct ApiOptions {
  /// Dashed edges of the knowledge graph's drawing join categories at least this similar.
  double graph_min_similarity = 0.5;
  /// The pictures of an object (the photo and the paper's figures) are scaled to this width.
  int figure_width = 480;
  /// Every object of a picture is shown, one after the other and left to right
  /// (vision::Perception::perceiveAll()); otherwise the largest alone.
  bool all_objects = false;
  /// The labels file where the colors a person corrects are kept with their pictures
  /// (session::ColorCorrections), for `hybridcat train --adapt --photos`; empty: none are.
  std::string corrections;
  /// With corrections: called once the last object of a picture whose color a person
  /// corrected is answered, to adapt perception to every kept correction. The pictures after
  /// it are perceived with what it gives, and the store widens to a color it adds (P15). Empty:
  /// perception stays as it started.
  std::function<Result<AdaptedPerception>()> adapt;
};

/// The supervisor session as a JSON API, independent of how requests arrive (docs/api.md): the
/// HTTP server, a watched folder or a camera call it from any thread, one call at a time
/// inside. Every decision gets an id that is unique across restarts of the server, so an
/// answer to a decision that is no longer pending (answered, discarded, or from before a
/// restart) is refused instead of being taken for the next one. Every change is published on
/// events() for the pages that follow it.
class SupervisorApi {
 public:
  static Result<std::unique_ptr<SupervisorApi>> create(session::Session session,
                                                       session::ImagePerceiver::Factory perception,
                                                       ApiOptions options = {});

  /// An object as feature values: {"values": [...]} in schema order, or {"features": {"color":
  /// [...], "shape": [...]}} by name; "source" (optional) names it in the episode log.
  /// "request_id" (optional) makes showing it exactly-once: a request of a name already
  /// answered gets the stored episode ({"episode": ..., "already_stored": true}), and one of
  /// the pending decision's name gets that decision again.
  Reply presentValues(const nlohmann::json& body);
  /// An object as an encoded picture (any format OpenCV decodes) named `name`.
  Reply presentEncodedImage(std::string_view bytes,
                            const std::string& name,
                            const std::string& request_id = {});
  /// An object as a decoded picture (a watched folder's file, a camera frame). With
  /// ApiOptions::all_objects every object in it is shown in turn, left to right: the first at
  /// once, each next one as soon as the one before is answered or discarded; the pending
  /// decision's "scene" says which of how many it is. Each object's request id is
  /// `request_id#N`, so the same picture sent again after a restart shows only the objects
  /// not yet stored.
  Reply presentImage(const cv::Mat& image,
                     const std::string& name,
                     const std::string& request_id = {});

  /// Lets takeFrame() take pictures from `camera` (a session::CameraSource); before serving.
  void attachCamera(std::unique_ptr<session::ObjectSource> camera);
  /// Shows the newest frame of the attached camera as an object.
  Reply takeFrame();

  /// The supervisor's answer to decision `id`: {"reward": "+"} (or -, 0, a word, the name of the
  /// right action) or {"correct_action": "name"}. Committed to the store before it returns.
  Reply reward(const std::string& id, const nlohmann::json& body);
  /// Drops pending decision `id` unanswered (and shows the next object of its picture).
  Reply discard(const std::string& id);
  /// Takes back the last stored step (and drops a pending decision and the objects of its
  /// picture still waiting).
  Reply undo();

  /// The person says decision `id`'s object is of another color: {"color": "brown"}. The
  /// object is cut out of its picture and kept in the labels file of ApiOptions::corrections;
  /// a second correction of the same object changes its row. The decision stays pending.
  Reply correctColor(const std::string& id, const nlohmann::json& body);

  /// The pending decision (or null), the counts, weights, actions and features.
  Reply state() const;
  /// The knowledge as `hybridcat kb show --json` prints it.
  Reply knowledge() const;
  /// The episode log, each episode with the weights after it where they are known.
  Reply history() const;
  /// The knowledge graph drawn by Graphviz (`hybridcat kb graph`), redrawn when it changed.
  Result<std::string> graphSvg();
  /// A picture of decision `id`'s object as PNG: "photo", "silhouette", "quarters", "shape",
  /// or for an object of a picture of several "scene" (every object numbered);
  /// nothing for an unknown id or name, or an object given as values. Kept for the newest
  /// object only.
  std::optional<std::string> figurePng(const std::string& id, std::string_view figure) const;

  /// Waits up to `timeout` until no decision is pending; whether none is.
  bool waitUntilIdle(std::chrono::milliseconds timeout);

  EventHub& events() { return events_; }

 private:
  struct Figures {
    std::string id;
    std::vector<std::pair<std::string, std::string>> png;  ///< name, PNG bytes
  };
  /// An object of a picture, as perception found it.
  struct PictureObject {
    vision::Percept percept;
    std::string source;
    std::string request_id;
    nlohmann::json scene;  ///< {"object": N, "objects": M} for one of several, else null
  };
  /// A picture of several objects whose objects are being shown.
  struct Scene {
    cv::Mat image;
    std::vector<vision::Segmentation> outlines;  ///< of every object, in the order shown
    std::deque<PictureObject> waiting;
  };
  /// The pending decision's picture, for a color correction.
  struct PendingPicture {
    std::string id;  ///< the decision's
    cv::Mat image;
    PictureObject object;
    std::string corrected_color;
    std::string corrected_picture;
  };

  SupervisorApi(session::Session session,
                session::ImagePerceiver::Factory perception,
                ApiOptions options);
  Status loadWeightHistory();
  /// Keeps the categories `episode` let fade, for the graph.
  void noteFaded(const io::Episode& episode);
  std::optional<Reply> seenBefore(const std::string& request_id) const;
  Reply presentScene(const cv::Mat& image, const std::string& name, const std::string& request_id);
  Reply presentNextOfScene();
  Reply presentObject(const cv::Mat& image,
                      PictureObject object,
                      nlohmann::json percept,
                      std::vector<std::pair<std::string, std::string>> extra_figures);
  Reply present(std::vector<double> values,
                const std::string& source,
                const std::string& request_id,
                std::optional<nlohmann::json> percept,
                std::optional<Figures> figures);
  nlohmann::json pendingJson() const;
  void publish(std::string_view kind);
  /// ApiOptions::adapt, once a corrected picture is done with: what it reports for the reply,
  /// or the error (the episode is stored either way).
  nlohmann::json adaptPerception();

  std::mutex camera_mutex_;
  std::unique_ptr<session::ObjectSource> camera_;
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  session::Session session_;
  session::ImagePerceiver perceiver_;
  ApiOptions options_;
  std::string run_id_;  ///< this server run's part of every decision id
  std::uint64_t decisions_ = 0;
  std::string pending_id_;
  std::optional<nlohmann::json> pending_percept_;
  std::optional<Figures> figures_;
  std::optional<Scene> scene_;
  std::optional<PendingPicture> picture_;
  bool corrected_since_adaptation_ = false;
  std::optional<session::ColorCorrections> corrections_;
  std::vector<nlohmann::json> weight_history_;  ///< {"episode": id, "weights": {...}}
  /// The categories the log shows fading, with the episode that did it, oldest first.
  std::vector<std::pair<std::int64_t, io::FadedCategory>> faded_;
  std::uint64_t version_ = 0;  ///< bumped by every change of the knowledge
  std::uint64_t graph_version_ = ~std::uint64_t{0};
  std::string graph_svg_;
  EventHub events_;
};

}  // namespace hybridcat::server
