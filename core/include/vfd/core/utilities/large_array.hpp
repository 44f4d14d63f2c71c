#pragma once
// Storage for the large per-element arrays of meshes, fields and images. Two
// things make filling a big fresh array slow that have nothing to do with the
// arithmetic: every fresh 4 KiB page costs a page fault on its first touch
// (serial in the kernel, and for a big mesh or a 4K painting more than the
// work done in it), and std::vector value-initialises (zeroes) arrays that are
// overwritten right after. LargeArrayAllocator maps big blocks directly, 2 MiB
// aligned and advised for transparent huge pages on Linux (one fault per
// 2 MiB instead of 512), and default-initialises elements constructed without
// arguments (so `LargeArray<double> a(n)` leaves the values indeterminate,
// like `new double[n]`). Small blocks use operator new. The hints change
// nothing but speed.
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace vfd {

namespace detail {
/// Blocks of at least this many bytes are mapped directly (huge pages).
inline constexpr std::size_t kLargeBlockBytes = std::size_t{512} << 10;
/// Maps `bytes` (>= kLargeBlockBytes) zero-filled; throws std::bad_alloc.
void* mapLargeBlock(std::size_t bytes);
/// Releases a block from mapLargeBlock with the same byte count.
void unmapLargeBlock(void* p, std::size_t bytes) noexcept;
}  // namespace detail

/// Advises transparent huge pages for the 2 MiB aligned pages inside
/// [data, data + bytes) (Linux; elsewhere a no-op). For storage that must stay
/// a plain std::vector: call it after reserve() and before the first write.
void adviseHugePages(const void* data, std::size_t bytes) noexcept;

/// reserve(n) on a std::vector, then adviseHugePages on its new storage.
template <class Vector>
void reserveHuge(Vector& v, std::size_t n) {
  v.reserve(n);
  if (n * sizeof(typename Vector::value_type) >= detail::kLargeBlockBytes)
    adviseHugePages(v.data(), n * sizeof(typename Vector::value_type));
}

/// Number of whole 2 MiB pages inside [data, data + bytes).
std::size_t wholeHugePages(const void* data, std::size_t bytes) noexcept;

/// Faults in the i-th whole 2 MiB page inside [data, data + bytes) for
/// writing (Linux 5.14+; elsewhere, or on an older kernel, nothing happens and
/// the first write faults it in).
void populateHugePage(const void* data, std::size_t bytes, std::size_t i) noexcept;

/// A std::vector of n zeros for storage that must stay a plain std::vector
/// (an image's pixels): its storage is advised for huge pages before the first
/// write, and its whole huge pages are faulted in by
/// `parallel_for(count, task)`, task(i) for page i, before the serial zero
/// fill, so that the faults run on every worker.
template <class T, class ParallelFor>
std::vector<T> largeZeroVector(std::size_t n, ParallelFor&& parallel_for) {
  std::vector<T> v;
  v.reserve(n);
  const std::size_t bytes = n * sizeof(T);
  adviseHugePages(v.data(), bytes);
  const void* data = v.data();
  const std::size_t pages = wholeHugePages(data, bytes);
  if (pages > 0)
    parallel_for(static_cast<int>(pages), [data, bytes](int i) {
      populateHugePage(data, bytes, static_cast<std::size_t>(i));
    });
  v.resize(n, T{});
  return v;
}

template <class T>
struct LargeArrayAllocator {
  using value_type = T;
  LargeArrayAllocator() noexcept = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= detail::kLargeBlockBytes) return static_cast<T*>(detail::mapLargeBlock(bytes));
    return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= detail::kLargeBlockBytes)
      detail::unmapLargeBlock(p, bytes);
    else
      ::operator delete(p, std::align_val_t(alignof(T)));
  }
  /// Default-initialisation for argument-less construction (no zeroing).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept {
    return true;
  }
};

/// std::vector with LargeArrayAllocator.
template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace vfd
