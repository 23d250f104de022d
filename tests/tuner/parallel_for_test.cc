// tuner::ParallelFor: every index once, and exceptions reach the caller (they used to escape
// a worker std::thread and terminate the program: exit 134 on a bad input that made a tuner
// task throw).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "synth/tuner/parallel_for.h"

namespace ftc::tuner {
namespace {

TEST(ParallelFor, EveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(100);
    ParallelFor(100, threads, [&](int i) { ++hits[static_cast<size_t>(i)]; });
    for (int i = 0; i < 100; ++i) EXPECT_EQ(hits[static_cast<size_t>(i)].load(), 1) << i;
  }
}

TEST(ParallelFor, RethrowsTheLowestFailingIndexWhateverTheThreadCount) {
  // Indices 37 and 61 throw; the caller sees index 37's exception with 1, 2, 4 and 8 threads.
  for (int threads : {1, 2, 4, 8}) {
    try {
      ParallelFor(100, threads, [](int i) {
        if (i == 37 || i == 61) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "task 37") << threads << " threads";
    }
  }
}

TEST(ParallelFor, StopsTakingNewIndicesAfterAFailure) {
  // One thread: nothing after the failing index runs.
  int ran_after = 0;
  EXPECT_THROW(ParallelFor(10, 1,
                           [&](int i) {
                             if (i > 3) ++ran_after;
                             if (i == 3) throw std::logic_error("stop");
                           }),
               std::logic_error);
  EXPECT_EQ(ran_after, 0);
}

}  // namespace
}  // namespace ftc::tuner
