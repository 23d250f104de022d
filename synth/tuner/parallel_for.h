#pragma once
// Runs task(0), ..., task(count - 1) on up to `threads` std::threads (0: one per hardware
// thread), each index exactly once. Tasks must write only their own results; the order in
// which they run is unspecified, so callers that combine results do it afterwards, in index
// order (this is what makes the tuner's output independent of the thread count).
//
// Exceptions: a task that throws stops its worker from taking new indices (the other workers
// finish the indices they hold, then stop too); after every thread has joined, the exception of
// the lowest failing index is rethrown in the caller, so the one reported does not depend on
// the thread count or on timing. Without this, an exception escaping a std::thread calls
// std::terminate.

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace ftc::tuner {

template <typename Task>
void ParallelFor(int count, int threads, Task&& task) {
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int n = std::max(1, std::min(count, threads > 0 ? threads : hardware));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  int error_index = std::numeric_limits<int>::max();
  std::exception_ptr error;
  auto worker = [&] {
    for (int i = next++; i < count && !failed.load(); i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace ftc::tuner
