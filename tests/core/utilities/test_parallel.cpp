#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {
namespace {

// A throw on one worker of several reaches the caller as its own type, after
// every worker has finished (no std::terminate, nothing left running).
TEST(ParallelChunks, AWorkersExceptionReachesTheCallerAfterTheJoin) {
  std::vector<int> done(4, 0);
  try {
    parallelChunks(
        4, 4,
        [&](long long b, long long, int w) {
          if (w == 2) throw EditError("chunk " + std::to_string(b));
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          done[w] = 1;
        },
        1);
    FAIL() << "no exception";
  } catch (const EditError& e) {
    EXPECT_STREQ(e.what(), "chunk 2");
  }
  // The other workers ran to the end of their chunks before the rethrow.
  EXPECT_EQ(done, (std::vector<int>{1, 1, 0, 1}));
}

// Two workers throw: exactly one exception arrives, the one thrown first.
TEST(ParallelChunks, TheFirstExceptionWins) {
  try {
    parallelChunks(
        2, 2,
        [&](long long, long long, int w) {
          if (w == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
          throw InvalidInputError("worker " + std::to_string(w));
        },
        1);
    FAIL() << "no exception";
  } catch (const InvalidInputError& e) {
    EXPECT_STREQ(e.what(), "worker 1");
  }
}

// With a stop flag, the workers that poll it leave their chunk early once
// another worker has thrown.
TEST(ParallelChunks, TheStopFlagLetsTheOthersLeaveEarly) {
  std::atomic<bool> stop{false};
  std::atomic<long long> visited{0};
  const long long n = 2'000'000;
  EXPECT_THROW(parallelChunks(
                   n, 2,
                   [&](long long b, long long e, int w) {
                     if (w == 1) throw IoError("disk full");
                     for (long long i = b; i < e && !stop.load(); ++i) {
                       visited.fetch_add(1, std::memory_order_relaxed);
                       if ((i - b) % 10000 == 0)
                         std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     }
                   },
                   1, &stop),
               IoError);
  EXPECT_TRUE(stop.load());
  EXPECT_LT(visited.load(), n / 2);
}

// One worker: the exception propagates directly.
TEST(ParallelChunks, InlineRunsPropagateToo) {
  EXPECT_THROW(parallelChunks(10, 1, [](long long, long long, int) { throw SolverError("x"); }),
               SolverError);
}

TEST(Cancellation, AFlagIsPolledAndThrowsTheTypedError) {
  EXPECT_FALSE(cancelRequested(nullptr));
  EXPECT_NO_THROW(throwIfCancelled(nullptr, "paint"));
  CancelFlag flag{false};
  EXPECT_FALSE(cancelRequested(&flag));
  EXPECT_NO_THROW(throwIfCancelled(&flag, "paint"));
  flag = true;
  EXPECT_TRUE(cancelRequested(&flag));
  try {
    throwIfCancelled(&flag, "paint");
    FAIL() << "no exception";
  } catch (const CancelledError& e) {
    EXPECT_STREQ(e.what(), "paint: cancelled");
    // A CancelledError is a vfd::Error (the CLI maps it to exit code 1).
    EXPECT_NE(dynamic_cast<const Error*>(&e), nullptr);
  }
}

}  // namespace
}  // namespace vfd
