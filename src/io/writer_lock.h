#pragma once

#include <chrono>
#include <string>

#include "hybridcat/core/result.h"

namespace hybridcat::io::detail {

/// The one writer of a task of a knowledge store: a lock on `<store>-writer` (the file's first
/// task) or `<store>-writer-<task>` (another), a file that holds the writer's process id and
/// goes away with the writer. A second writer of the task is refused at once with the first
/// one's process id (after waiting up to `wait` for it to leave); readers do not take it.
class WriterLock {
 public:
  /// `task`: empty for the file's first task.
  static Result<WriterLock> acquire(const std::string& store_path,
                                    std::chrono::milliseconds wait = {},
                                    const std::string& task = {});

  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&&) = delete;
  WriterLock(const WriterLock&) = delete;
  ~WriterLock();

 private:
  WriterLock(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

}  // namespace hybridcat::io::detail
