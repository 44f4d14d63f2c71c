// Large arrays: huge-page arithmetic and the zero vector whose pages are
// faulted in by the caller's parallel loop.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "vfd/core/utilities/large_array.hpp"

namespace vfd {
namespace {

constexpr std::uintptr_t kMiB2 = std::uintptr_t{2} << 20;

const void* at(std::uintptr_t address) {
  return reinterpret_cast<const void*>(address);
}

TEST(LargeArray, WholeHugePagesCountsOnlyAlignedPagesInside) {
  EXPECT_EQ(wholeHugePages(at(kMiB2), kMiB2), 1u);
  EXPECT_EQ(wholeHugePages(at(kMiB2 + 100), kMiB2), 0u);      // straddles two pages
  EXPECT_EQ(wholeHugePages(at(kMiB2 + 100), 3 * kMiB2), 2u);  // [4 MiB, 8 MiB)
  EXPECT_EQ(wholeHugePages(at(kMiB2 - 1), 2 * kMiB2 + 1), 2u);
  EXPECT_EQ(wholeHugePages(at(kMiB2), kMiB2 - 1), 0u);
  EXPECT_EQ(wholeHugePages(at(0), 0), 0u);
}

TEST(LargeArray, LargeZeroVectorIsZeroAndPopulatesEveryWholePageOnce) {
  const std::size_t n = 3 * (std::size_t{1} << 20) + 123;  // 12 MiB of floats and a bit
  std::multiset<int> pages;
  int count = -1;
  const std::vector<float> v = largeZeroVector<float>(n, [&](int c, auto&& task) {
    count = c;
    for (int i = 0; i < c; ++i) {
      task(i);
      pages.insert(i);
    }
  });
  ASSERT_EQ(v.size(), n);
  for (float x : v) ASSERT_EQ(x, 0.0f);
  EXPECT_EQ(static_cast<std::size_t>(count), wholeHugePages(v.data(), n * sizeof(float)));
  EXPECT_GE(count, 5);  // 12 MiB hold at least five whole 2 MiB pages
  EXPECT_EQ(pages.size(), static_cast<std::size_t>(count));
  EXPECT_EQ(std::set<int>(pages.begin(), pages.end()).size(), pages.size());
}

TEST(LargeArray, SmallZeroVectorCallsNoTask) {
  int calls = 0;
  const std::vector<double> v = largeZeroVector<double>(1000, [&](int c, auto&&) { calls += c; });
  EXPECT_EQ(v, std::vector<double>(1000, 0.0));
  EXPECT_EQ(calls, 0);
}

TEST(LargeArray, ElementsAreUsableLikeAVector) {
  LargeArray<int> a(300000);  // mapped (>= 512 KiB), not zeroed by the allocator
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<int>(i);
  EXPECT_EQ(a[299999], 299999);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % kMiB2, 0u);  // 2 MiB aligned
  LargeArray<int> b = a;
  EXPECT_EQ(b, a);
}

}  // namespace
}  // namespace vfd
