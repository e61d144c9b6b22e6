#include "hybridcat/server/folder_feeder.h"

#include <utility>

namespace hybridcat::server {

FolderFeeder::FolderFeeder(SupervisorApi& api,
                           session::WatchedFolderSource folder,
                           std::chrono::milliseconds poll,
                           std::function<void(const std::string&)> report)
    : api_(api),
      folder_(std::move(folder)),
      poll_(poll),
      report_(std::move(report)),
      thread_([this] { run(); }) {}

FolderFeeder::~FolderFeeder() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool FolderFeeder::sleep(std::chrono::milliseconds duration) {
  std::unique_lock lock(mutex_);
  return !wake_.wait_for(lock, duration, [this] { return stopping_; });
}

void FolderFeeder::run() {
  while (sleep(poll_)) {
    if (!api_.waitUntilIdle(poll_)) continue;
    auto item = folder_.poll();
    if (!item) continue;
    if (!item->image) {
      if (report_) report_(item->image.error().message);
      continue;
    }
    const Reply shown = api_.presentImage(*item->image, item->source);
    if (shown.status >= 400 && report_) report_(shown.body.value("error", std::string("refused")));
  }
}

}  // namespace hybridcat::server
