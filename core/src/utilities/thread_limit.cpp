#include "vfd/core/utilities/thread_limit.hpp"

#include <algorithm>
#include <atomic>

namespace vfd {

namespace {
std::atomic<int> g_limit{0};
thread_local int t_cap = 0;

int smaller(int a, int b) {
  if (a <= 0) return b;
  if (b <= 0) return a;
  return std::min(a, b);
}
}  // namespace

void setThreadLimit(int n) {
  g_limit.store(std::max(n, 0), std::memory_order_relaxed);
}

int threadLimit() {
  return smaller(g_limit.load(std::memory_order_relaxed), t_cap);
}

ThreadCapScope::ThreadCapScope(int n) : previous_(t_cap) {
  t_cap = smaller(t_cap, std::max(n, 0));
}

ThreadCapScope::~ThreadCapScope() {
  t_cap = previous_;
}

}  // namespace vfd
