#pragma once
// Internal: the workers paint() runs its parallel loops on. One pool per
// paint() call: its threads start once and serve the dozens of loops of every
// layer (stroke making by chunks of cells, compositing by blocks, per-row
// passes), each index handed out from a shared counter so that uneven blocks
// balance. A loop's result never depends on which worker ran which index: the
// bodies write disjoint outputs per index.
//
// Own threads rather than OpenCV's parallel_for_: the author's reference needs
// nothing else from OpenCV, and a `vfd paint` that does not load it starts
// faster (OpenCV's core pulls in the BLAS, TBB and X11 libraries).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace vfd::painterly::detail {

class WorkerPool {
 public:
  /// `threads` workers, the calling thread included (0: resolveThreads(0),
  /// all cores under the process's thread limit); 1 starts no thread.
  /// Throws std::system_error when a thread cannot be started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads that work on a loop, the caller included.
  int size() const { return static_cast<int>(threads_.size()) + 1; }

  /// Calls body(i) for every i in [0, n) on the workers and the calling
  /// thread, and returns when all are done. The first exception a body throws
  /// is rethrown here (the indices not yet started are skipped). A loop
  /// started from inside a body runs inline on that thread.
  template <class F>
  void run(int n, F&& body) {
    if (n <= 0) return;
    if (threads_.empty() || n == 1 || insideBody()) {
      for (int i = 0; i < n; ++i) body(i);
      return;
    }
    using Fn = std::remove_reference_t<F>;
    runErased(n, const_cast<void*>(static_cast<const void*>(&body)),
              [](void* f, int i) { (*static_cast<Fn*>(f))(i); });
  }

 private:
  using Body = void (*)(void*, int);
  static bool insideBody();
  void runErased(int n, void* context, Body body);
  void work();  // one thread's share of the current loop
  void workerLoop();
  void stopAll();  // stops and joins the threads

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::uint64_t generation_ = 0;  // loops started (guarded by mutex_)
  int busy_ = 0;                  // workers still in the current loop (mutex_)
  bool stop_ = false;             // (mutex_)
  // The current loop (written before generation_ is advanced).
  void* context_ = nullptr;
  Body body_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;  // the first body exception (mutex_)
};

}  // namespace vfd::painterly::detail
