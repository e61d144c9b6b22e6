#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hybridcat::eval::detail {

/// Threads to use for `requested` (0: every core), never more than `jobs`.
inline std::size_t threadCount(std::size_t requested, std::size_t jobs) {
  std::size_t threads = requested;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, std::min(threads, jobs));
}

/// Calls body(i) for every i in [0, jobs) on `threads` threads. Each job writes only its own
/// result slot, so the outcome does not depend on scheduling. The first exception is rethrown.
template <typename Body>
void parallelFor(std::size_t jobs, std::size_t threads, Body&& body) {
  threads = threadCount(threads, jobs);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs; i = next++) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace hybridcat::eval::detail
