#include "vfd/core/utilities/large_array.hpp"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vfd {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
std::size_t roundUp(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

#if defined(__linux__)
void* detail::mapLargeBlock(std::size_t bytes) {
  const std::size_t size = roundUp(bytes);
  // Over-map by one huge page, then trim to a 2 MiB aligned range.
  void* raw =
      mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > base) munmap(raw, aligned - base);
  const std::size_t tail = base + size + kHugePage - (aligned + size);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + size), tail);
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, size, MADV_HUGEPAGE);  // advisory: ignored where THP is off
  return p;
}

void detail::unmapLargeBlock(void* p, std::size_t bytes) noexcept {
  munmap(p, roundUp(bytes));
}

void adviseHugePages(const void* data, std::size_t bytes) noexcept {
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t last = (begin + bytes) / kHugePage * kHugePage;
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

void populateHugePage(const void* data, std::size_t bytes, std::size_t i) noexcept {
#if defined(MADV_POPULATE_WRITE)
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  if (i < wholeHugePages(data, bytes))
    madvise(reinterpret_cast<void*>(first + i * kHugePage), kHugePage, MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
  (void)i;
#endif
}
#else
void* detail::mapLargeBlock(std::size_t bytes) {
  void* p = std::aligned_alloc(kHugePage, roundUp(bytes));
  if (!p) throw std::bad_alloc();
  return p;
}

void detail::unmapLargeBlock(void* p, std::size_t) noexcept {
  std::free(p);
}

void adviseHugePages(const void*, std::size_t) noexcept {}

void populateHugePage(const void*, std::size_t, std::size_t) noexcept {}
#endif

std::size_t wholeHugePages(const void* data, std::size_t bytes) noexcept {
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t last = (begin + bytes) / kHugePage * kHugePage;
  return last > first ? (last - first) / kHugePage : 0;
}

}  // namespace vfd
