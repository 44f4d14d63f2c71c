#pragma once
// Internal: the interface of libvfd_core_cholmod.so, the plugin through which
// SparseCholesky factors with CHOLMOD (VFD_HAVE_CHOLMOD). CHOLMOD brings the
// BLAS, LAPACK, METIS and OpenMP with it, a dozen libraries that take longer
// to load than most commands take to run; as a plugin they are loaded on the
// first factorisation, so a command that never factors (`vfd paint`, `vfd
// texsynth` on a plane) does not pay for them. Both sides are built from this
// header by the same build.
#include <complex>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace vfd::cholmod_plugin {

/// An array in std::malloc's memory, owned: CHOLMOD's factor arrays are
/// handed over in it without a copy (a factor is tens of megabytes).
template <class T>
class MallocArray {
 public:
  MallocArray() = default;
  /// Takes p (from std::malloc, or null when size is 0).
  MallocArray(T* p, std::size_t size) : data_(p), size_(size) {}
  /// size elements, not initialised. Throws std::bad_alloc.
  static MallocArray allocate(std::size_t size) {
    T* p = static_cast<T*>(std::malloc(size > 0 ? size * sizeof(T) : 1));
    if (!p) throw std::bad_alloc();
    return MallocArray(p, size);
  }
  MallocArray(MallocArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  MallocArray& operator=(MallocArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  MallocArray(const MallocArray&) = delete;
  MallocArray& operator=(const MallocArray&) = delete;
  ~MallocArray() { std::free(data_); }

  std::size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

/// The factor L L^H = P A P^T in compressed columns (diagonal first): column
/// j's rows and values are [colptr[j], colptr[j + 1]); perm[i] is the row of
/// A that becomes row i.
template <class Scalar>
struct Factor {
  bool ok = false;
  std::vector<int> perm, colptr;
  MallocArray<int> rows;
  MallocArray<Scalar> values;
};

/// A symmetric (Hermitian) matrix of order n by its lower triangle in
/// compressed columns, rows sorted.
template <class Scalar>
struct LowerTriangle {
  int n = 0;
  const int* colptr = nullptr;
  const int* rows = nullptr;
  const Scalar* values = nullptr;
};

struct Api {
  /// The METIS ordering (postordered) that factorise_* would compute for a
  /// matrix of a's pattern (a.values is not read); empty on failure.
  std::vector<int> (*order)(const LowerTriangle<double>& a);
  /// Simplicial LL^T; ok = false when the matrix is not positive definite.
  /// ordering: null for a METIS ordering (postordered), else n entries used
  /// as the permutation exactly as given (a Factor::perm of a matrix with
  /// the same pattern gives the factor METIS would, without ordering again).
  Factor<double> (*factorise_real)(const LowerTriangle<double>& a, const int* ordering);
  Factor<std::complex<double>> (*factorise_complex)(const LowerTriangle<std::complex<double>>& a,
                                                    const int* ordering);
};

/// The plugin's functions, loading it on first use. Thread-safe. Throws
/// vfd::Error naming the module when it cannot be loaded.
const Api& api();

}  // namespace vfd::cholmod_plugin

/// The plugin's one exported symbol (looked up by name, with C linkage: the
/// name is the plugin interface, hence not camelBack).
// NOLINTNEXTLINE(readability-identifier-naming)
extern "C" const vfd::cholmod_plugin::Api* vfd_core_cholmod_api();
