#pragma once
// The process's thread budget: `--threads N` of the command line. Every thread
// count core resolves (resolveThreads, utilities/parallel.hpp) is capped by
// it, so an option left at its default (0 = all hardware threads) obeys the
// command line without being handed the count. Libraries with pools of their
// own (OpenBLAS, OpenMP) read their limits from the environment when they are
// loaded; the command line sets those before it loads a command's module
// (app/front.cpp).
namespace vfd {

/// Caps every resolved thread count at n (main thread included); 0 removes
/// the cap. Thread-safe; meant to be set once, before work starts.
void setThreadLimit(int n);

/// The cap in force on the calling thread (0 = none): the smaller of
/// setThreadLimit's and the innermost ThreadCapScope's.
int threadLimit();

/// Caps the thread counts the constructing thread resolves at n while it
/// lives (0: no cap of its own). A loop that already runs on several workers
/// sets a cap of 1 in each, so the loops they call run inline instead of
/// multiplying the threads. Nests: the smaller cap wins.
class ThreadCapScope {
 public:
  explicit ThreadCapScope(int n);
  ~ThreadCapScope();
  ThreadCapScope(const ThreadCapScope&) = delete;
  ThreadCapScope& operator=(const ThreadCapScope&) = delete;

 private:
  int previous_;
};

}  // namespace vfd
