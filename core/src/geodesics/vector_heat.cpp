#include "vfd/core/geodesics/vector_heat.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <numbers>
#include <string>
#include <thread>

#include "geodesics/laplacian_pattern.hpp"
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

// Per corner k = 3f + c: the rotation carrying T_i to T_j along the edge
// i -> j opposite corner c (half-edge 3f + (c + 1) % 3).
std::vector<Complex> cornerRotations(const Mesh& mesh, int threads) {
  std::vector<Complex> r(3 * static_cast<size_t>(mesh.numFaces()));
  parallelChunks(mesh.numFaces(), threads, [&](long long lo, long long hi, int) {
    for (long long f = lo; f < hi; ++f)
      for (int c = 0; c < 3; ++c) {
        const int h = static_cast<int>(3 * f + (c + 1) % 3);
        const double rho = reverseAngle(mesh, h) + std::numbers::pi - mesh.halfedgeAngle(h);
        r[3 * f + c] = std::polar(1.0, rho);
      }
  });
  return r;
}
}  // namespace

Eigen::SparseMatrix<Complex> connectionLaplacian(const Mesh& mesh) {
  return LaplacianPattern(mesh).connection(cornerHalfCotangents(mesh), cornerRotations(mesh, 0));
}

HeatGeodesics::Companion VectorHeat::companion() {
  // The complex system lives between the two steps only.
  auto system = std::make_shared<Eigen::SparseMatrix<Complex>>();
  HeatGeodesics::Companion c;
  c.assemble = [this, system](const LaplacianPattern& pattern,
                              const std::vector<double>& half_cotangents, double t,
                              const Eigen::VectorXd& mass) {
    const Mesh& m = *mesh_;
    *system = pattern.connection(half_cotangents, cornerRotations(m, 1)) * Complex(t, 0.0);
    for (int v = 0; v < m.numVertices(); ++v) system->coeffRef(v, v) += mass[v];
    gradients_.emplace(m);
  };
  // The connection Laplacian has the cotangent Laplacian's pattern.
  c.factorise = [this, system](const std::vector<int>* ordering) {
    vector_ = std::make_shared<const SparseCholesky<Complex>>(*system, threads_, ordering);
    *system = Eigen::SparseMatrix<Complex>();
  };
  return c;
}

VectorHeat::VectorHeat(std::shared_ptr<const Mesh> mesh, const VectorHeatOptions& options)
    : mesh_(mesh),
      threads_(options.threads),
      scalar_(mesh, HeatGeodesicOptions{options.time_factor, options.threads}, companion()) {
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
  const std::vector<Vec2> grad = gradients_->faceGradients(res.radius, threads_);
  res.angle.resize(n);
  parallelChunks(n, threads_, [&](long long lo, long long hi, int) {
    for (int v = static_cast<int>(lo); v < hi; ++v) {
      const Vec3 d = m.position(v) - xc;
      const Vec2 dir = d.norm() < near ? m.vertexFrame(v).toLocal(d) : gradients_->at(grad, v);
      res.angle[v] =
          dir.squaredNorm() > 0.0 ? wrapToPi(std::atan2(dir.y(), dir.x()) - res.transport[v]) : 0.0;
    }
  });
  return res;
}

}  // namespace vfd
