#pragma once
// The outgoing half-edges of one vertex, as Mesh::outgoing returns them: the
// entries of a contiguous list, each plus one offset. An ordinary mesh stores
// every vertex's fan (offset 0); a plane grid stores one list per kind of
// vertex (corner, side, interior) relative to the vertex's first half-edge,
// and every fan is that list shifted by it, so a big grid keeps no per-vertex
// fan at all (mesh.hpp). A VertexFan is a view: it stays valid as long as the
// mesh it came from.
#include <compare>
#include <cstddef>
#include <iterator>

namespace vfd {

class VertexFan {
 public:
  /// Random-access iterator over the half-edge ids (yields them by value).
  class Iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = int;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = int;

    Iterator() = default;
    Iterator(const int* p, int offset) : p_(p), offset_(offset) {}
    int operator*() const { return *p_ + offset_; }
    int operator[](difference_type k) const { return p_[k] + offset_; }
    Iterator& operator++() {
      ++p_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator old = *this;
      ++p_;
      return old;
    }
    Iterator& operator--() {
      --p_;
      return *this;
    }
    Iterator operator--(int) {
      Iterator old = *this;
      --p_;
      return old;
    }
    Iterator& operator+=(difference_type k) {
      p_ += k;
      return *this;
    }
    Iterator& operator-=(difference_type k) {
      p_ -= k;
      return *this;
    }
    friend Iterator operator+(Iterator a, difference_type k) { return a += k; }
    friend Iterator operator+(difference_type k, Iterator a) { return a += k; }
    friend Iterator operator-(Iterator a, difference_type k) { return a -= k; }
    friend difference_type operator-(const Iterator& a, const Iterator& b) { return a.p_ - b.p_; }
    friend bool operator==(const Iterator& a, const Iterator& b) { return a.p_ == b.p_; }
    friend std::strong_ordering operator<=>(const Iterator& a, const Iterator& b) {
      return a.p_ <=> b.p_;
    }

   private:
    const int* p_ = nullptr;
    int offset_ = 0;
  };

  VertexFan() = default;
  /// The half-edges list[k] + offset for k in [0, size).
  VertexFan(const int* list, int size, int offset) : list_(list), size_(size), offset_(offset) {}

  Iterator begin() const { return {list_, offset_}; }
  Iterator end() const { return {list_ + size_, offset_}; }
  std::size_t size() const { return static_cast<std::size_t>(size_); }
  bool empty() const { return size_ == 0; }
  /// k in [0, size()).
  int operator[](std::size_t k) const { return list_[k] + offset_; }
  int front() const { return list_[0] + offset_; }
  int back() const { return list_[size_ - 1] + offset_; }

 private:
  const int* list_ = nullptr;
  int size_ = 0;
  int offset_ = 0;
};

}  // namespace vfd
