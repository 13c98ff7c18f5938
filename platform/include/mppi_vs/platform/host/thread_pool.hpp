// Host executor for the MPPI core: a fixed pool of threads created once at
// start-up. run() hands every worker a contiguous share of the indices and
// blocks until all are done; it allocates nothing.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <type_traits>
#include <thread>
#include <vector>

namespace mppi_vs::platform {

class ThreadPool {
 public:
  /// workers >= 1; the calling thread is worker 0, workers - 1 threads are started.
  explicit ThreadPool(int workers) : workers_(workers < 1 ? 1 : workers) {
    threads_.reserve(static_cast<std::size_t>(workers_ - 1));
    for (int w = 1; w < workers_; ++w) threads_.emplace_back([this, w] { thread_main(w); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    start_.notify_all();
    for (auto& t : threads_) t.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int workers() const { return workers_; }

  /// Calls f(index, worker) for every index in [0, n).
  template <class F>
  void run(int n, F&& f) {
    using Fn = std::remove_reference_t<F>;
    if (workers_ == 1) {
      for (int i = 0; i < n; ++i) f(i, 0);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = [](void* ctx, int i, int w) { (*static_cast<Fn*>(ctx))(i, w); };
      ctx_ = static_cast<void*>(&f);
      count_ = n;
      pending_ = workers_ - 1;
      ++generation_;
    }
    start_.notify_all();
    work(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }

 private:
  void work(int w) {
    const int begin = count_ * w / workers_, end = count_ * (w + 1) / workers_;
    for (int i = begin; i < end; ++i) job_(ctx_, i, w);
  }

  void thread_main(int w) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      work(w);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --pending_;
      }
      done_.notify_one();
    }
  }

  const int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  void (*job_)(void*, int, int) = nullptr;
  void* ctx_ = nullptr;
  int count_ = 0;
  int pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace mppi_vs::platform
