#pragma once
// Internal: the interface of libvfd_core_cholmod.so, the plugin through which
// SparseCholesky factors with CHOLMOD (VFD_HAVE_CHOLMOD). CHOLMOD brings the
// BLAS, LAPACK, METIS and OpenMP with it, a dozen libraries that take longer
// to load than most commands take to run; as a plugin they are loaded on the
// first factorisation, so a command that never factors (`vfd paint`, `vfd
// texsynth` on a plane) does not pay for them. Both sides are built from this
// header by the same build.
#include <complex>
#include <vector>

namespace vfd::cholmod_plugin {

/// The factor L L^H = P A P^T in compressed columns (diagonal first): column
/// j's rows and values are [colptr[j], colptr[j + 1]); perm[i] is the row of
/// A that becomes row i.
template <class Scalar>
struct Factor {
  bool ok = false;
  std::vector<int> perm, colptr, rows;
  std::vector<Scalar> values;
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
