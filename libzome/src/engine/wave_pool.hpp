#pragma once
// Private to zome_engine: the workers of the fill search's parallel parts (the first level's
// subtrees in optfill.cpp, batches of projections in surface_cache.cpp).
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace zome::detail {

// std::threads that sleep on a condition variable between jobs. OpenMP's workers spin between
// parallel regions, which on a loaded machine cost more CPU than the search did (measured: 12 s
// instead of 4 s of CPU time for one model, docs/engine.md).
class WavePool {
public:
  static WavePool& instance();
  // Runs task(0) … task(n − 1) on the caller and up to `threads` − 1 workers; returns when all
  // are done. A second caller while the pool is busy runs its tasks itself (results do not
  // depend on who runs a task). The first exception thrown by a task is rethrown here.
  void run(int n, int threads, const std::function<void(int)>& task);
  ~WavePool();

private:
  void drain();
  void work();
  std::mutex busy_, mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0, next_ = 0, pending_ = 0, active_ = 0, helpers_ = 0;
  long generation_ = 0;
  bool quit_ = false;
  std::exception_ptr error_;
};

// The thread count the caller asked for (GrowOptions::threads sets OpenMP's), 1 inside OpenMP.
int searchThreads();

// f(i) for i in [0, n), on the pool when n is large enough to pay for waking it (`allowed`
// false: on the caller).
void parallelFor(long n, bool allowed, const std::function<void(long)>& f);

}  // namespace zome::detail
