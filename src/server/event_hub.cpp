#include "hybridcat/server/event_hub.h"

namespace hybridcat::server {

void EventHub::publish(std::string data) {
  {
    std::lock_guard lock(mutex_);
    ++newest_.sequence;
    newest_.data = std::move(data);
  }
  changed_.notify_all();
}

std::optional<EventHub::Message> EventHub::waitAfter(std::uint64_t seen,
                                                     std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || newest_.sequence > seen; });
  if (closed_ || newest_.sequence <= seen) return std::nullopt;
  return newest_;
}

std::uint64_t EventHub::latest() const {
  std::lock_guard lock(mutex_);
  return newest_.sequence;
}

void EventHub::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventHub::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

}  // namespace hybridcat::server
