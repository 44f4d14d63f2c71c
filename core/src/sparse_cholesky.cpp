#include "sparse_cholesky.hpp"

#include <complex>

#ifdef VFD_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#include <mutex>
#else
#include <Eigen/SparseCholesky>
#endif

namespace vfd {

template <class Scalar>
struct SparseCholesky<Scalar>::Impl {
#ifdef VFD_HAVE_CHOLMOD
  // Simplicial: with Debian's reference BLAS the supernodal solves are slower.
  // METIS nested dissection: 5.0M entries in L on the 150.8K-vertex bunny
  // against 6.6M with AMD.
  Eigen::CholmodSimplicialLLT<Matrix, Eigen::Lower> solver;
  std::mutex mutex;
#else
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> solver;
#endif
};

template <class Scalar>
SparseCholesky<Scalar>::SparseCholesky(const Matrix& a) : impl_(std::make_unique<Impl>()) {
#ifdef VFD_HAVE_CHOLMOD
  impl_->solver.cholmod().nmethods = 1;
  impl_->solver.cholmod().method[0].ordering = CHOLMOD_METIS;
#endif
  impl_->solver.compute(a);
}

template <class Scalar>
SparseCholesky<Scalar>::~SparseCholesky() = default;

template <class Scalar>
bool SparseCholesky<Scalar>::ok() const {
  return impl_->solver.info() == Eigen::Success;
}

template <class Scalar>
typename SparseCholesky<Scalar>::Vector SparseCholesky<Scalar>::solve(const Vector& b) const {
#ifdef VFD_HAVE_CHOLMOD
  const std::lock_guard<std::mutex> lock(impl_->mutex);
#endif
  return impl_->solver.solve(b);
}

template class SparseCholesky<double>;
template class SparseCholesky<std::complex<double>>;

}  // namespace vfd
