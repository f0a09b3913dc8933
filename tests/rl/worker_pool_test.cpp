#include "worker_pool.h"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace asl::rl::internal {
namespace {

TEST(WorkerPoolTest, EveryWorkerRunsOncePerCallOnItsOwnThread) {
  constexpr int kWorkers = 3;
  constexpr int kCalls = 200;
  WorkerPool pool(kWorkers);
  ASSERT_EQ(pool.workers(), kWorkers);
  // each worker writes only its own slots: the pool's hand-over must make them visible here
  std::vector<int> runs(kWorkers, 0);
  std::vector<std::thread::id> home(kWorkers);
  std::vector<bool> same_thread(kWorkers, true);
  std::vector<long long> sums(kWorkers, 0);
  for (int call = 0; call < kCalls; ++call) {
    pool.Run([&](int w) {
      if (runs[w] == 0) {
        home[w] = std::this_thread::get_id();
      } else if (home[w] != std::this_thread::get_id()) {
        same_thread[w] = false;
      }
      ++runs[w];
      sums[w] += call;
    });
  }
  const long long expected_sum = static_cast<long long>(kCalls) * (kCalls - 1) / 2;
  for (int w = 0; w < kWorkers; ++w) {
    EXPECT_EQ(runs[w], kCalls) << "worker " << w;
    EXPECT_TRUE(same_thread[w]) << "worker " << w << " moved between threads";
    EXPECT_EQ(sums[w], expected_sum);
  }
  EXPECT_EQ(home[0], std::this_thread::get_id()) << "worker 0 is the calling thread";
  EXPECT_NE(home[1], home[2]);
}

TEST(WorkerPoolTest, ATaskExceptionIsRethrownAndThePoolStaysUsable) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.Run([](int w) {
    if (w == 1) throw std::runtime_error("worker 1 failed");
  }),
               std::runtime_error);
  EXPECT_THROW(pool.Run([](int w) {
    if (w == 0) throw std::runtime_error("worker 0 failed");
  }),
               std::runtime_error);
  std::atomic<int> ran{0};
  pool.Run([&](int) { ++ran; });
  EXPECT_EQ(ran.load(), 2);
}

}  // namespace
}  // namespace asl::rl::internal
