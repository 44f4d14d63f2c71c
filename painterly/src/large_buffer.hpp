#pragma once
// Internal: the big per-image arrays of a painting (canvas, reference, flags,
// output). Faulting fresh memory in 4 KiB page by page is what a 4K painting
// spent most of its time on (on the VM we measure on: ~0.7 s for 100 MB,
// serial in the kernel, more than all the painting), so on Linux these arrays
// ask for transparent huge pages before their first touch. The hint changes
// nothing but speed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vfd::painterly::detail {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// Asks for huge pages on the whole 2 MiB pages inside [p, p + bytes) (only
/// where the memory is untouched does it make a difference). No-op elsewhere.
inline void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (a + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t hi = (a + bytes) & ~(kHugePage - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// An uninitialised array of a trivial type, 2 MiB aligned, with the huge-page
/// hint. Move-only.
template <class T>
class LargeBuffer {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  LargeBuffer() = default;
  explicit LargeBuffer(std::size_t n) : size_(n) {
    if (n == 0) return;
    const std::size_t bytes = (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (!p) throw std::bad_alloc();
    adviseHugePages(p, bytes);
    data_.reset(static_cast<T*>(p));
  }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

/// A vector of n zeros whose storage got the huge-page hint before it was
/// written (for arrays handed out in std::vector, like Image::pixels). Its
/// whole huge pages are faulted in by `parallelFor(count, body(i))` (one call
/// per 2 MiB page) before the serial zero fill, so that the costly part runs
/// on every core.
template <class ParallelFor>
std::vector<float> largeZeroVector(std::size_t n, ParallelFor&& parallelFor) {
  std::vector<float> v;
  v.reserve(n);
  const std::size_t bytes = n * sizeof(float);
  adviseHugePages(v.data(), bytes);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  const auto a = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t lo = (a + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t hi = (a + bytes) & ~(kHugePage - 1);
  if (hi > lo)
    parallelFor(static_cast<int>((hi - lo) / kHugePage), [lo](int i) {
      // Failure (an older kernel) only means the fill below faults them in.
      madvise(reinterpret_cast<void*>(lo + static_cast<std::uintptr_t>(i) * kHugePage), kHugePage,
              MADV_POPULATE_WRITE);
    });
#else
  (void)parallelFor;
#endif
  v.resize(n, 0.0f);
  return v;
}

}  // namespace vfd::painterly::detail
