#include "vfd/core/geodesics/vector_heat.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <numbers>
#include <string>
#include <thread>

#include "numerical/sparse_cholesky.hpp"
#include "vfd/core/mesh/corner_transport.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

namespace {
using Complex = std::complex<double>;

// Normalized angle, at the head vertex j of half-edge h (i -> j), of the
// direction j -> i: the second edge of j's corner in h's face.
double reverseAngle(const Mesh& m, int h) {
  const int k = Mesh::next(h);
  const int j = m.tail(k);
  return m.halfedgeAngle(k) + m.cornerAngle(Mesh::faceOf(k), Mesh::cornerOf(k)) / m.angleScale(j);
}

void checkFace(const Mesh& m, const SurfacePoint& p) {
  if (p.face < 0 || p.face >= m.numFaces())
    throw InvalidInputError("vector heat: center face " + std::to_string(p.face) +
                            " is out of range [0, " + std::to_string(m.numFaces()) + ")");
}
}  // namespace

Eigen::SparseMatrix<Complex> connectionLaplacian(const Mesh& mesh) {
  std::vector<Eigen::Triplet<Complex>> trip;
  trip.reserve(static_cast<size_t>(mesh.numFaces()) * 12);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const double w = halfCotangent(mesh, f, c);
      const int h = 3 * f + (c + 1) % 3;  // i -> j, opposite corner c
      const int i = mesh.tail(h), j = mesh.head(h);
      // Rotation carrying T_i to T_j along the edge.
      const double rho = reverseAngle(mesh, h) + std::numbers::pi - mesh.halfedgeAngle(h);
      const Complex r_ij = std::polar(1.0, rho);
      trip.emplace_back(i, i, w);
      trip.emplace_back(j, j, w);
      trip.emplace_back(i, j, -w * std::conj(r_ij));
      trip.emplace_back(j, i, -w * r_ij);
    }
  }
  Eigen::SparseMatrix<Complex> L(mesh.numVertices(), mesh.numVertices());
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

VectorHeat::VectorHeat(std::shared_ptr<const Mesh> mesh, const VectorHeatOptions& options)
    : mesh_(mesh),
      threads_(options.threads),
      scalar_(mesh, HeatGeodesicOptions{options.time_factor, options.threads}),
      gradients_(*mesh_) {
  const Mesh& m = *mesh_;
  const double t = scalar_.time();
  Eigen::SparseMatrix<Complex> A = connectionLaplacian(m) * Complex(t, 0.0);
  for (int v = 0; v < m.numVertices(); ++v) A.coeffRef(v, v) += scalar_.mass()[v];
  // The connection Laplacian has the cotangent Laplacian's pattern.
  vector_ = std::make_shared<const SparseCholesky<Complex>>(A, options.threads,
                                                            &scalar_.factorOrdering());
  if (!vector_->ok())
    throw SolverError("vector heat: factorising M + t L_conn failed (degenerate mesh?)");
}

Eigen::VectorXcd VectorHeat::diffuseVector(const Eigen::VectorXcd& rhs) const {
  return vector_->solve(rhs);
}

std::vector<double> VectorHeat::transport(const SurfacePoint& center) const {
  const Mesh& m = *mesh_;
  checkFace(m, center);
  const int n = m.numVertices();
  // e1 of the center's face frame, moved into each vertex frame of the face
  // along the ray from the vertex towards the center.
  const Vec2 x = center.local(m);
  Eigen::VectorXcd y0 = Eigen::VectorXcd::Zero(n);
  for (int c = 0; c < 3; ++c) {
    const double beta = cornerRayAngle(m, center.face, c, x);
    const Vec2 w = faceToVertexFrame(m, center.face, c, Vec2(1, 0), beta);
    y0[m.face(center.face)[c]] += std::max(center.bary[c], 1e-3) * Complex(w.x(), w.y());
  }
  const Eigen::VectorXcd y = diffuseVector(y0);
  std::vector<double> out(n, 0.0);
  parallelChunks(n, threads_, [&](long long lo, long long hi, int) {
    for (long long v = lo; v < hi; ++v) out[v] = std::arg(y[v]);
  });
  return out;
}

LogMapResult VectorHeat::logMap(const SurfacePoint& center) const {
  const Mesh& m = *mesh_;
  checkFace(m, center);
  const int n = m.numVertices();
  LogMapResult res;
  // The vector and scalar solves are independent: run them side by side.
  if (resolveThreads(threads_) > 1) {
    std::exception_ptr error;
    std::thread vector([&] {
      try {
        res.transport = transport(center);
      } catch (...) {
        error = std::current_exception();
      }
    });
    try {
      res.radius = scalar_.distance(center);
    } catch (...) {
      vector.join();
      throw;
    }
    vector.join();
    if (error) std::rethrow_exception(error);
  } else {
    res.transport = transport(center);
    res.radius = scalar_.distance(center);
  }
  // The geodesic from the center arrives at v along grad(radius); the
  // transport preserves its angle to the center frame, so the polar angle is
  // arg(grad radius) - arg(transported e1). Around the center, where the
  // distance is not smooth, the tangent projection of the chord is used.
  const Vec3 xc = center.position(m);
  const double near = 2.0 * m.meanEdgeLength();
  const std::vector<Vec2> grad = gradients_.faceGradients(res.radius, threads_);
  res.angle.resize(n);
  parallelChunks(n, threads_, [&](long long lo, long long hi, int) {
    for (int v = static_cast<int>(lo); v < hi; ++v) {
      const Vec3 d = m.position(v) - xc;
      const Vec2 dir = d.norm() < near ? m.vertexFrame(v).toLocal(d) : gradients_.at(grad, v);
      res.angle[v] =
          dir.squaredNorm() > 0.0 ? wrapToPi(std::atan2(dir.y(), dir.x()) - res.transport[v]) : 0.0;
    }
  });
  return res;
}

}  // namespace vfd
