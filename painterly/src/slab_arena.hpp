#pragma once
// Internal: append-only storage that several threads fill at once, each
// through its own Writer, in contiguous spans that never move.
//
// Why: a layer's per-stroke tables (the author brush's stamp rows) are made
// in parallel chunks; one growing array per chunk copied itself on every
// growth and left most of its last 2 MiB huge page unused, and fresh memory
// is what a painting spends most on. Here writers cut spans from slabs of
// shared 2 MiB blocks (a mutex per slab, not per span), and clear() keeps the
// blocks for the next layer. Addresses depend on thread timing; contents do
// not.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "vfd/core/utilities/large_array.hpp"

namespace vfd::painterly::detail {

template <class T>
class SlabArena {
 public:
  /// Elements per slab and per block (a block is one 2 MiB huge page).
  static constexpr std::size_t kSlab =
      std::max<std::size_t>(1, (std::size_t{128} << 10) / sizeof(T));
  static constexpr std::size_t kBlock =
      std::max<std::size_t>(kSlab, (std::size_t{2} << 20) / sizeof(T));

  /// One thread's cursor into the arena.
  class Writer {
   public:
    explicit Writer(SlabArena& arena) : arena_(&arena) {}
    /// Room for n elements (indeterminate values), contiguous, valid until
    /// the arena's clear().
    T* take(std::size_t n) {
      if (n > left_) arena_->slab(n, next_, left_);
      T* p = next_;
      next_ += n;
      left_ -= n;
      return p;
    }

   private:
    SlabArena* arena_;
    T* next_ = nullptr;
    std::size_t left_ = 0;
  };

  /// Forgets every span (writers made before must not be used again); the
  /// blocks stay for reuse.
  void clear() {
    const std::lock_guard<std::mutex> lock(mutex_);
    block_ = 0;
    used_ = 0;
  }

 private:
  /// A slab of at least max(n, kSlab) elements into (p, count).
  void slab(std::size_t n, T*& p, std::size_t& count) {
    const std::size_t want = std::max(n, kSlab);
    const std::lock_guard<std::mutex> lock(mutex_);
    while (block_ < blocks_.size() && blocks_[block_].size() - used_ < want) ++block_, used_ = 0;
    if (block_ == blocks_.size()) {
      blocks_.emplace_back(std::max(want, kBlock));  // default-initialised: untouched
      used_ = 0;
    }
    p = blocks_[block_].data() + used_;
    count = want;
    used_ += want;
  }

  std::mutex mutex_;
  std::vector<LargeArray<T>> blocks_;
  std::size_t block_ = 0, used_ = 0;  // the block being cut, and how much of it is cut
};

}  // namespace vfd::painterly::detail
