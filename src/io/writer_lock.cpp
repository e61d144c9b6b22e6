#include "writer_lock.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>
#include <utility>

namespace hybridcat::io::detail {
namespace {

struct flock wholeFile(short type) {
  struct flock lock {};
  lock.l_type = type;
  lock.l_whence = SEEK_SET;
  lock.l_start = 0;
  lock.l_len = 0;
  return lock;
}

// The process id the holder of the lock on `fd` wrote into the file. A holder writes it just
// after taking the lock, so a file found empty is read again for a little while.
std::string holderPid(int fd) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    char text[32] = {};
    const ssize_t length = ::pread(fd, text, sizeof text - 1, 0);
    std::string pid(text, length > 0 ? static_cast<std::size_t>(length) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    if (!pid.empty()) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return {};
}

}  // namespace

Result<WriterLock> WriterLock::acquire(const std::string& store_path,
                                       std::chrono::milliseconds wait,
                                       const std::string& task) {
  const std::string path = store_path + "-writer" + (task.empty() ? "" : "-" + task);
  const auto deadline = std::chrono::steady_clock::now() + wait;
  // The file is removed by the writer that leaves; one who opened it just before then holds
  // a lock on a file that is gone, so the lock counts only if the path still names it.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      return Error{ErrorCode::IoError, store_path + ": cannot take the writer's lock " + path +
                                           " (" + std::strerror(errno) + ")"};
    }
    // An open file description's lock (not a process's): a second writer in the same process
    // is refused too, and closing another descriptor of the file does not release it.
    struct flock lock = wholeFile(F_WRLCK);
    if (::fcntl(fd, F_OFD_SETLK, &lock) != 0) {
      struct flock holder = wholeFile(F_WRLCK);
      const bool held = ::fcntl(fd, F_OFD_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
      if (!held) {
        ::close(fd);
        continue;  // the holder left meanwhile: try again
      }
      if (std::chrono::steady_clock::now() < deadline) {
        ::close(fd);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        --attempt;  // waiting for the writer to leave is not a race lost
        continue;
      }
      const std::string pid = holderPid(fd);
      ::close(fd);
      return Error{ErrorCode::IoError,
                   store_path + (task.empty() ? "" : " (task " + task + ")") + ": in use by " +
                       (pid.empty() ? std::string("another writer") : "process " + pid) +
                       " (a session or server writes to it); stop it first, or read it with "
                       "`hybridcat kb show`, `history`, `graph` or `export`"};
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      // Without the id in the file the lock still holds; a refusal then names no process.
      if (::ftruncate(fd, 0) == 0) (void)!::write(fd, pid.data(), pid.size());
      return WriterLock(path, fd);
    }
    ::close(fd);
  }
  return Error{ErrorCode::IoError, store_path + ": cannot take the writer's lock " + path};
}

WriterLock::WriterLock(WriterLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

WriterLock::~WriterLock() {
  if (fd_ < 0) return;
  // Removed while still locked, so that nobody takes a lock on it after it is gone.
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace hybridcat::io::detail
