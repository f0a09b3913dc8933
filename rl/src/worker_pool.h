#pragma once

// Private: a tiny fork-join pool with fixed thread identities. Worker w always runs on the
// same OS thread (worker 0 is the calling thread), so the trainer can give each environment a
// home thread (Bullet is not thread-safe across threads touching one world).

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace asl::rl::internal {

class WorkerPool {
 public:
  /// `workers` >= 1 threads in total, `workers − 1` of them started here.
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Runs task(w) for every worker w in [0, workers) in parallel and waits for all; the first
  /// exception thrown by a task is rethrown here. Not re-entrant.
  void Run(const std::function<void(int worker)>& task);

  int workers() const { return workers_; }

 private:
  void Loop(int worker);

  int workers_ = 1;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  long long generation_ = 0;
  int pending_ = 0;
  bool quit_ = false;
  std::exception_ptr error_;
};

}  // namespace asl::rl::internal
