#include "tie/engine/instrumented_threads.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tie {
namespace {

// One region at a time (a second one waits), jobs taken in order under the mutex: the pool is
// for correctness checking, not for speed.
class InstrumentedPool {
 public:
  static InstrumentedPool& instance() {
    static InstrumentedPool pool;
    return pool;
  }

  void run(std::size_t jobs, int threads, void (*job)(void*, std::size_t), void* context) {
    if (in_region) {  // nested: this thread is already one of a region's workers
      for (std::size_t i = 0; i < jobs; ++i) job(context, i);
      return;
    }
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return !busy_; });
    busy_ = true;
    job_ = job;
    context_ = context;
    jobs_ = jobs;
    next_ = 0;
    pending_ = jobs;
    error_ = nullptr;
    helpers_ = std::min<int>(std::max(threads, 1) - 1, int(workers_.size()));
    ++generation_;
    wake_.notify_all();
    work(lock);  // the caller is one of the region's threads
    done_.wait(lock, [&] { return pending_ == 0 && active_ == 0; });
    busy_ = false;
    const std::exception_ptr error = error_;
    lock.unlock();
    idle_.notify_one();
    if (error) std::rethrow_exception(error);
  }

  ~InstrumentedPool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

 private:
  InstrumentedPool() {
    const unsigned n = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i + 1 < n; ++i) workers_.emplace_back([this, i] { loop(int(i)); });
  }

  // Takes jobs until none is left; called with the lock held.
  void work(std::unique_lock<std::mutex>& lock) {
    ++active_;
    while (next_ < jobs_) {
      const std::size_t i = next_++;
      lock.unlock();
      in_region = true;
      try {
        job_(context_, i);
      } catch (...) {
        const std::lock_guard error_lock(error_mutex_);
        if (!error_) error_ = std::current_exception();
      }
      in_region = false;
      lock.lock();
      --pending_;
    }
    --active_;
    done_.notify_all();
  }

  void loop(int index) {
    std::unique_lock lock(mutex_);
    unsigned long long seen = 0;
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (index < helpers_) work(lock);
    }
  }

  static thread_local bool in_region;

  std::mutex mutex_, error_mutex_;
  std::condition_variable wake_, done_, idle_;
  std::vector<std::thread> workers_;
  void (*job_)(void*, std::size_t) = nullptr;
  void* context_ = nullptr;
  std::size_t jobs_ = 0, next_ = 0, pending_ = 0;
  int helpers_ = 0, active_ = 0;
  unsigned long long generation_ = 0;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
};

thread_local bool InstrumentedPool::in_region = false;

}  // namespace

void runOnInstrumentedThreads(std::size_t jobs, int threads, void (*job)(void*, std::size_t),
                              void* context) {
  if (jobs == 0) return;
  if (threads <= 1 || jobs == 1) {
    for (std::size_t i = 0; i < jobs; ++i) job(context, i);
    return;
  }
  InstrumentedPool::instance().run(jobs, threads, job, context);
}

}  // namespace tie
