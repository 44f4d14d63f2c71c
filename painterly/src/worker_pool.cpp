#include "worker_pool.hpp"

#include "vfd/core/utilities/parallel.hpp"

namespace vfd::painterly::detail {

namespace {

// Set on a thread while it runs a body: nested loops run inline.
thread_local bool inside_a_body = false;

class InsideBody {
 public:
  InsideBody() : previous_(inside_a_body) { inside_a_body = true; }
  ~InsideBody() { inside_a_body = previous_; }
  InsideBody(const InsideBody&) = delete;
  InsideBody& operator=(const InsideBody&) = delete;

 private:
  bool previous_;
};

}  // namespace

WorkerPool::WorkerPool(int threads) {
  const int n = resolveThreads(threads);
  threads_.reserve(n > 1 ? n - 1 : 0);
  try {
    for (int i = 1; i < n; ++i) threads_.emplace_back([this] { workerLoop(); });
  } catch (...) {  // no thread to be had: the ones started are stopped first
    stopAll();
    throw;
  }
}

WorkerPool::~WorkerPool() {
  stopAll();
}

void WorkerPool::stopAll() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

bool WorkerPool::insideBody() {
  return inside_a_body;
}

void WorkerPool::work() {
  const InsideBody inside;
  while (!failed_.load(std::memory_order_relaxed)) {
    const int i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= n_) return;
    try {
      body_(context_, i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
}

void WorkerPool::workerLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    finished_.notify_one();
  }
}

void WorkerPool::runErased(int n, void* context, Body body) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    context_ = context;
    body_ = body;
    n_ = n;
    next_.store(0, std::memory_order_relaxed);
    failed_.store(false, std::memory_order_relaxed);
    error_ = nullptr;
    busy_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  wake_.notify_all();
  work();
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return busy_ == 0; });
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace vfd::painterly::detail
