#include "wave_pool.hpp"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace zome::detail {

WavePool& WavePool::instance() {
  static WavePool pool;
  return pool;
}

void WavePool::run(int n, int threads, const std::function<void(int)>& task) {
  std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
  if (!busy.owns_lock() || threads <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    while ((int)workers_.size() < threads - 1) workers_.emplace_back([this] { work(); });
    task_ = &task;
    count_ = n;
    next_ = 0;
    pending_ = n;
    error_ = nullptr;
    helpers_ = threads - 1;
    ++generation_;
  }
  wake_.notify_all();
  drain();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0 && active_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

WavePool::~WavePool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WavePool::drain() {
  while (true) {
    int i;
    const std::function<void(int)>* task;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!task_ || next_ >= count_) return;
      i = next_++;
      task = task_;
    }
    try {
      (*task)(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_all();
  }
}

void WavePool::work() {
  long seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || (generation_ != seen && helpers_ > 0); });
      if (quit_) return;
      seen = generation_;
      --helpers_;
      ++active_;
    }
    drain();
    std::lock_guard<std::mutex> lock(mutex_);
    --active_;
    done_.notify_all();
  }
}

int searchThreads() {
#ifdef _OPENMP
  return omp_in_parallel() ? 1 : omp_get_max_threads();
#else
  return 1;
#endif
}

void parallelFor(long n, bool allowed, const std::function<void(long)>& f) {
  const int threads = allowed && n >= 48 ? searchThreads() : 1;
  if (threads <= 1) {
    for (long i = 0; i < n; ++i) f(i);
    return;
  }
  const int chunks = (int)std::min<long>(n, 8L * threads);
  WavePool::instance().run(chunks, threads, [&](int c) {
    for (long i = n * c / chunks; i < n * (c + 1) / chunks; ++i) f(i);
  });
}

}  // namespace zome::detail
