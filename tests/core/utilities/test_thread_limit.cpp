#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/thread_limit.hpp"

namespace vfd {
namespace {

// Restores "no limit" however a test ends.
struct NoLimitAfter {
  ~NoLimitAfter() { setThreadLimit(0); }
};

TEST(ThreadLimit, CapsEveryResolvedCountTheDefaultsToo) {
  const NoLimitAfter restore;
  const int hw = resolveThreads(0);
  EXPECT_GE(hw, 1);
  EXPECT_EQ(resolveThreads(3), 3);
  setThreadLimit(1);
  EXPECT_EQ(threadLimit(), 1);
  EXPECT_EQ(resolveThreads(0), 1);
  EXPECT_EQ(resolveThreads(4), 1);
  EXPECT_EQ(chunkWorkers(1 << 20, 0), 1);
  setThreadLimit(2);
  EXPECT_EQ(resolveThreads(4), 2);
  EXPECT_EQ(resolveThreads(1), 1);
  setThreadLimit(0);
  EXPECT_EQ(resolveThreads(0), hw);
  EXPECT_EQ(resolveThreads(5), 5);
}

TEST(ThreadLimit, ScopesCapTheirOwnThreadAndNest) {
  const NoLimitAfter restore;
  EXPECT_EQ(threadLimit(), 0);
  {
    const ThreadCapScope three(3);
    EXPECT_EQ(resolveThreads(8), 3);
    {
      const ThreadCapScope one(1);
      EXPECT_EQ(resolveThreads(8), 1);
      const ThreadCapScope wider(4);  // the smaller cap stays
      EXPECT_EQ(resolveThreads(8), 1);
    }
    EXPECT_EQ(resolveThreads(8), 3);
    setThreadLimit(2);
    EXPECT_EQ(resolveThreads(8), 2);
    int other = -1;
    std::thread([&] { other = resolveThreads(8); }).join();  // no scope there
    EXPECT_EQ(other, 2);
    setThreadLimit(0);
    std::thread([&] { other = resolveThreads(8); }).join();
    EXPECT_EQ(other, 8);
  }
  EXPECT_EQ(threadLimit(), 0);
  EXPECT_EQ(resolveThreads(8), 8);
}

// Under a limit of 1, parallelChunks runs every chunk on the calling thread.
TEST(ThreadLimit, ParallelChunksRunInlineUnderALimitOfOne) {
  const NoLimitAfter restore;
  setThreadLimit(1);
  std::set<std::thread::id> seen;
  std::atomic<long long> covered{0};
  parallelChunks(
      1 << 16, 4,
      [&](long long b, long long e, int w) {
        EXPECT_EQ(w, 0);
        seen.insert(std::this_thread::get_id());
        covered += e - b;
      },
      1);
  EXPECT_EQ(covered.load(), 1 << 16);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(*seen.begin(), std::this_thread::get_id());
}

}  // namespace
}  // namespace vfd
