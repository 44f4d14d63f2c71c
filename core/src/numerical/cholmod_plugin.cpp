// libvfd_core_cholmod.so: CHOLMOD's factorisation for SparseCholesky (see
// cholmod_plugin.hpp).
#include "numerical/cholmod_plugin.hpp"

#include <cholmod.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace vfd::cholmod_plugin {

namespace {

// A fresh 4 KiB page costs a fault on its first touch, and the factor and
// CHOLMOD's workspace are tens of megabytes written once: blocks from 4 MiB
// up are advised for transparent huge pages (one fault per 2 MiB) before
// anything touches them. Advisory only: nothing changes but speed.
constexpr std::size_t kHugePage = std::size_t{2} << 20;

void* adviseHuge(void* p, std::size_t bytes) {
  if (p && bytes >= 2 * kHugePage) {
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
    const std::uintptr_t last = (begin + bytes) / kHugePage * kHugePage;
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  return p;
}

void* hugeMalloc(std::size_t bytes) {
  return adviseHuge(std::malloc(bytes), bytes);
}
void* hugeCalloc(std::size_t count, std::size_t size) {
  return adviseHuge(std::calloc(count, size), count * size);
}
void* hugeRealloc(void* p, std::size_t bytes) {
  return adviseHuge(std::realloc(p, bytes), bytes);
}

// CHOLMOD allocates through SuiteSparse_config (SuiteSparse 5: not reset by
// cholmod_start). Set once, when the plugin's interface is first asked for,
// before any CHOLMOD call; only this plugin uses CHOLMOD in the process, and
// free() still frees every block.
bool installAllocator() {
  SuiteSparse_config.malloc_func = hugeMalloc;
  SuiteSparse_config.calloc_func = hugeCalloc;
  SuiteSparse_config.realloc_func = hugeRealloc;
  return true;
}

template <class Scalar>
struct CholmodType;
template <>
struct CholmodType<double> {
  static constexpr int kXtype = CHOLMOD_REAL;
};
template <>
struct CholmodType<std::complex<double>> {
  static constexpr int kXtype = CHOLMOD_COMPLEX;
};

// CHOLMOD's view of a (no copy).
template <class Scalar>
cholmod_sparse view(const LowerTriangle<Scalar>& a) {
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<size_t>(a.n);
  A.nzmax = static_cast<size_t>(a.colptr[a.n]);
  A.p = const_cast<int*>(a.colptr);
  A.i = const_cast<int*>(a.rows);
  A.x = const_cast<Scalar*>(a.values);
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = CholmodType<Scalar>::kXtype;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

void startCommon(cholmod_common& c) {
  cholmod_start(&c);
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_METIS;  // 5.0M entries in L on the bunny x4, 6.6M with AMD
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.final_ll = 1;
  c.print = 0;
}

std::vector<int> order(const LowerTriangle<double>& a) {
  cholmod_common c;
  startCommon(c);
  cholmod_sparse A = view(a);
  A.xtype = CHOLMOD_PATTERN;  // the pattern decides the ordering
  std::vector<int> perm;
  if (cholmod_factor* L = cholmod_analyze(&A, &c)) {
    const int* p = static_cast<const int*>(L->Perm);
    perm.assign(p, p + a.n);
    cholmod_free_factor(&L, &c);
  }
  cholmod_finish(&c);
  return perm;
}

template <class Scalar>
Factor<Scalar> factorise(const LowerTriangle<Scalar>& a, const int* ordering) {
  Factor<Scalar> out;
  const int n = a.n;
  cholmod_common c;
  startCommon(c);
  if (ordering) {
    // METIS is most of a factorisation's time; a given ordering is final.
    c.method[0].ordering = CHOLMOD_GIVEN;
    c.postorder = 0;
  }
  cholmod_sparse A = view(a);
  cholmod_factor* L = ordering ? cholmod_analyze_p(&A, const_cast<int*>(ordering), nullptr, 0, &c)
                               : cholmod_analyze(&A, &c);
  if (L) {
    cholmod_factorize(&A, L, &c);
    // LL^T, simplicial, columns in order (monotonic) but not packed; packed
    // below in place, each column moving towards the front (column j starts
    // at or after the total length of the columns before it), and the
    // arrays are taken over instead of copied.
    if (c.status == CHOLMOD_OK && L->minor == static_cast<size_t>(n) &&
        cholmod_change_factor(L->xtype, 1, 0, 0, 1, L, &c) && L->is_monotonic) {
      const int* p = static_cast<const int*>(L->p);
      const int* nz = static_cast<const int*>(L->nz);
      int* i = static_cast<int*>(L->i);
      Scalar* x = static_cast<Scalar*>(L->x);
      const int* perm = static_cast<const int*>(L->Perm);
      out.perm.assign(perm, perm + n);
      out.colptr.resize(n + 1);
      out.colptr[0] = 0;
      for (int j = 0; j < n; ++j) out.colptr[j + 1] = out.colptr[j] + nz[j];
      for (int j = 0; j < n; ++j)
        if (p[j] != out.colptr[j]) {
          std::memmove(i + out.colptr[j], i + p[j], sizeof(int) * nz[j]);
          std::memmove(x + out.colptr[j], x + p[j], sizeof(Scalar) * nz[j]);
        }
      // Allocated by hugeMalloc (std::malloc); cholmod_free_factor skips
      // the null pointers left behind.
      out.rows = MallocArray<int>(i, out.colptr[n]);
      out.values = MallocArray<Scalar>(x, out.colptr[n]);
      L->i = nullptr;
      L->x = nullptr;
      out.ok = true;
    }
    cholmod_free_factor(&L, &c);
  }
  cholmod_finish(&c);
  return out;
}

constexpr Api kApi{order, factorise<double>, factorise<std::complex<double>>};

}  // namespace

}  // namespace vfd::cholmod_plugin

extern "C" __attribute__((visibility("default"))) const vfd::cholmod_plugin::Api*
vfd_core_cholmod_api() {  // NOLINT(readability-identifier-naming): see cholmod_plugin.hpp
  static const bool installed = vfd::cholmod_plugin::installAllocator();
  (void)installed;
  return &vfd::cholmod_plugin::kApi;
}
