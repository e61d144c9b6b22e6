#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

namespace hybridcat::server {

/// Tells every listener (the pages open in browsers) that the session changed. A listener
/// remembers the last sequence number it saw and waits for a later one; it always gets the
/// newest message, so a slow listener skips to the present instead of queueing the past.
class EventHub {
 public:
  struct Message {
    std::uint64_t sequence = 0;
    std::string data;  ///< one line of JSON
  };

  /// Publishes `data` (one line) to every listener.
  void publish(std::string data);

  /// Waits up to `timeout` for a message later than `seen`: the newest one, or nothing on a
  /// timeout or once close() was called.
  std::optional<Message> waitAfter(std::uint64_t seen, std::chrono::milliseconds timeout);

  /// The sequence number of the newest message (0: none yet).
  std::uint64_t latest() const;

  /// Wakes every listener for good: the server is stopping.
  void close();
  bool closed() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  Message newest_;
  bool closed_ = false;
};

}  // namespace hybridcat::server
