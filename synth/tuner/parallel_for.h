#pragma once
// Runs task(0), ..., task(count - 1) on up to `threads` std::threads (0: one per hardware
// thread), each index exactly once. Tasks must write only their own results; the order in
// which they run is unspecified, so callers that combine results do it afterwards, in index
// order (this is what makes the tuner's output independent of the thread count).

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace ftc::tuner {

template <typename Task>
void ParallelFor(int count, int threads, Task&& task) {
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int n = std::max(1, std::min(count, threads > 0 ? threads : hardware));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) task(i);
  };
  if (n == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace ftc::tuner
