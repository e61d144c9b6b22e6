#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "hybridcat/server/supervisor_api.h"
#include "hybridcat/session/object_source.h"

namespace hybridcat::server {

/// Shows the API every new picture of a watched folder, one at a time: the next only once the
/// person has answered the last. Runs on its own thread until destroyed. `report` hears of
/// pictures that could not be shown (unreadable, no object), which are skipped.
class FolderFeeder {
 public:
  FolderFeeder(SupervisorApi& api,
               session::WatchedFolderSource folder,
               std::chrono::milliseconds poll,
               std::function<void(const std::string&)> report);
  FolderFeeder(const FolderFeeder&) = delete;
  FolderFeeder& operator=(const FolderFeeder&) = delete;
  ~FolderFeeder();

 private:
  void run();
  bool sleep(std::chrono::milliseconds duration);  ///< false once stopping

  SupervisorApi& api_;
  session::WatchedFolderSource folder_;
  std::chrono::milliseconds poll_;
  std::function<void(const std::string&)> report_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace hybridcat::server
