#pragma once
// Minimal data-parallel loop over std::thread (no thread pool: each call
// starts and joins its workers, which is cheap next to the loops it serves).
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "vfd/core/utilities/thread_limit.hpp"

namespace vfd {

/// Number of worker threads for a `threads` option: 0 means all hardware
/// threads, anything else is taken as given (at least 1); either way at most
/// the process's threadLimit() when one is set.
inline int resolveThreads(int threads) {
  int n = threads;
  if (n <= 0) {
    const unsigned hw = std::thread::hardware_concurrency();
    n = hw == 0 ? 1 : static_cast<int>(hw);
  }
  const int limit = threadLimit();
  return limit > 0 ? std::min(n, limit) : n;
}

/// Calls fn(begin, end, worker) on contiguous chunks covering [0, n), one chunk
/// per worker; worker is 0..workers-1 and chunks are in order, so per-worker
/// results concatenated by worker id are in index order. Runs inline when one
/// worker suffices or n is below min_per_thread per worker.
///
/// An exception thrown by fn on any worker reaches the caller: every worker is
/// joined first, then the first exception thrown (in time) is rethrown and the
/// others are dropped. When `stop` is given it is set as soon as a worker
/// throws, so workers that poll it can leave their chunk early.
template <class Fn>
void parallelChunks(long long n, int threads, Fn&& fn, long long min_per_thread = 4096,
                    std::atomic<bool>* stop = nullptr) {
  if (n <= 0) return;
  int workers = std::max(1, resolveThreads(threads));
  workers =
      static_cast<int>(std::min<long long>(workers, std::max<long long>(1, n / min_per_thread)));
  if (workers == 1) {
    fn(0LL, n, 0);
    return;
  }
  std::exception_ptr first;
  std::mutex firstMutex;
  auto guarded = [&](long long begin, long long end, int w) {
    try {
      fn(begin, end, w);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(firstMutex);
      if (!first) first = std::current_exception();
      if (stop != nullptr) stop->store(true, std::memory_order_relaxed);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (int w = 1; w < workers; ++w)
    pool.emplace_back([&, w] { guarded(n * w / workers, n * (w + 1) / workers, w); });
  guarded(0LL, n / workers, 0);
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

/// Number of workers parallelChunks will use for n items.
inline int chunkWorkers(long long n, int threads, long long min_per_thread = 4096) {
  const int workers = std::max(1, resolveThreads(threads));
  return static_cast<int>(std::min<long long>(workers, std::max<long long>(1, n / min_per_thread)));
}

}  // namespace vfd
