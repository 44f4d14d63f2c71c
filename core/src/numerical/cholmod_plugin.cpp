// libvfd_core_cholmod.so: CHOLMOD's factorisation for SparseCholesky (see
// cholmod_plugin.hpp).
#include "numerical/cholmod_plugin.hpp"

#include <cholmod.h>

#include <algorithm>

namespace vfd::cholmod_plugin {

namespace {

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

template <class Scalar>
Factor<Scalar> factorise(const LowerTriangle<Scalar>& a) {
  Factor<Scalar> out;
  const int n = a.n;
  cholmod_common c;
  cholmod_start(&c);
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_METIS;  // 5.0M entries in L on the bunny x4, 6.6M with AMD
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.final_ll = 1;
  c.print = 0;
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<size_t>(n);
  A.nzmax = static_cast<size_t>(a.colptr[n]);
  A.p = const_cast<int*>(a.colptr);
  A.i = const_cast<int*>(a.rows);
  A.x = const_cast<Scalar*>(a.values);
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = CholmodType<Scalar>::kXtype;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  cholmod_factor* L = cholmod_analyze(&A, &c);
  if (L) {
    cholmod_factorize(&A, L, &c);
    if (c.status == CHOLMOD_OK && L->minor == static_cast<size_t>(n) &&
        cholmod_change_factor(L->xtype, 1, 0, 1, 1, L, &c)) {
      const int* p = static_cast<const int*>(L->p);
      const int* nz = static_cast<const int*>(L->nz);
      const int* i = static_cast<const int*>(L->i);
      const Scalar* x = static_cast<const Scalar*>(L->x);
      const int* perm = static_cast<const int*>(L->Perm);
      out.perm.assign(perm, perm + n);
      out.colptr.resize(n + 1);
      out.colptr[0] = 0;
      for (int j = 0; j < n; ++j) out.colptr[j + 1] = out.colptr[j] + nz[j];
      out.rows.resize(out.colptr[n]);
      out.values.resize(out.colptr[n]);
      for (int j = 0; j < n; ++j) {
        std::copy(i + p[j], i + p[j] + nz[j], out.rows.begin() + out.colptr[j]);
        std::copy(x + p[j], x + p[j] + nz[j], out.values.begin() + out.colptr[j]);
      }
      out.ok = true;
    }
    cholmod_free_factor(&L, &c);
  }
  cholmod_finish(&c);
  return out;
}

constexpr Api kApi{factorise<double>, factorise<std::complex<double>>};

}  // namespace

}  // namespace vfd::cholmod_plugin

extern "C" __attribute__((visibility("default"))) const vfd::cholmod_plugin::Api*
vfd_core_cholmod_api() {  // NOLINT(readability-identifier-naming): see cholmod_plugin.hpp
  return &vfd::cholmod_plugin::kApi;
}
