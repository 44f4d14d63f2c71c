#include "vfd/core/geodesics/geodesic_heat.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "geodesics/laplacian_pattern.hpp"
#include "numerical/sparse_cholesky.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

double halfCotangent(const Mesh& m, int f, int c) {
  const auto& t = m.face(f);
  const Vec3 a = m.position(t[(c + 1) % 3]) - m.position(t[c]);
  const Vec3 b = m.position(t[(c + 2) % 3]) - m.position(t[c]);
  return 0.5 * a.dot(b) / a.cross(b).norm();
}

Eigen::SparseMatrix<double> cotanLaplacian(const Mesh& mesh) {
  return LaplacianPattern(mesh).cotangent(cornerHalfCotangents(mesh));
}

Eigen::VectorXd vertexAreas(const Mesh& mesh) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(mesh.numVertices());
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) a[mesh.face(f)[c]] += mesh.faceArea(f) / 3.0;
  return a;
}

HeatGeodesics::HeatGeodesics(std::shared_ptr<const Mesh> mesh, const HeatGeodesicOptions& options)
    : HeatGeodesics(std::move(mesh), options, Companion{}) {}

HeatGeodesics::HeatGeodesics(std::shared_ptr<const Mesh> mesh, const HeatGeodesicOptions& options,
                             Companion companion)
    : mesh_(std::move(mesh)), threads_(options.threads) {
  if (!mesh_ || mesh_->numFaces() == 0) throw InvalidInputError("heat geodesics: empty mesh");
  if (!(options.time_factor > 0))
    throw InvalidInputError("heat geodesics: time_factor " + std::to_string(options.time_factor) +
                            " must be positive");
  const Mesh& m = *mesh_;
  const double h = m.meanEdgeLength();
  t_ = options.time_factor * h * h;
  const LaplacianPattern pattern(m, threads_);

  // Every system has the cotangent Laplacian's pattern: one ordering (METIS,
  // the costliest step of the set-up) for all of them, computed from the
  // pattern on one thread while the other assembles the values and
  // everything else that does not need the ordering; then the factorisations at
  // once, each on one thread (so that none depends on the thread count),
  // with that ordering (the factors are those of their own orderings,
  // numerical/sparse_cholesky.hpp). METIS thus never runs beside anything
  // that could run METIS too.
  std::vector<int> ordering;
  Eigen::SparseMatrix<double> A, B;
  auto assemble = [&] {
    // One worker: the other is ordering.
    const std::vector<double> half_cot = cornerHalfCotangents(m, 1);
    const Eigen::SparseMatrix<double> L = pattern.cotangent(half_cot);
    mass_ = vertexAreas(m);
    A = L * t_;
    B = L;
    // The Poisson system is singular (constants per component); a shift of a
    // tiny multiple of the mass makes it definite without moving the
    // solution of a zero-mean right-hand side noticeably.
    const double shift = 1e-10;
    for (int v = 0; v < m.numVertices(); ++v) {
      A.coeffRef(v, v) += mass_[v];
      B.coeffRef(v, v) += shift * mass_[v] / (h * h);
    }
    if (companion.assemble) companion.assemble(pattern, half_cot, t_, mass_);
    buildOperators(half_cot);
  };
  parallelChunks(
      2, threads_,
      [&](long long b, long long e, int) {
        for (long long k = b; k < e; ++k) {
          if (k == 0)
            ordering = SparseCholesky<double>::fillReducingOrdering(
                pattern.size(), pattern.colptr(), pattern.rows());
          else
            assemble();
        }
      },
      1);
  const std::vector<int>* given = ordering.empty() ? nullptr : &ordering;
  // The companion's factorisation (the largest) on one worker, M + tL and
  // the shifted L after each other on the other.
  const int first = companion.factorise ? 0 : 1;
  std::shared_ptr<const SparseCholesky<double>> factors[2];
  parallelChunks(
      3 - first, threads_,
      [&](long long b, long long e, int) {
        for (long long k = b + first; k < e + first; ++k) {
          if (k == 0)
            companion.factorise(given);
          else
            factors[k - 1] =
                std::make_shared<const SparseCholesky<double>>(k == 1 ? A : B, threads_, given);
        }
      },
      1);
  heat_ = std::move(factors[0]);
  poisson_ = std::move(factors[1]);
  if (!heat_->ok())
    throw SolverError("heat geodesics: factorising M + tL failed (degenerate mesh?)");
  if (!poisson_->ok())
    throw SolverError("heat geodesics: factorising the cotangent Laplacian failed");
}

void HeatGeodesics::buildOperators(const std::vector<double>& half_cotangents) {
  const Mesh& m = *mesh_;
  grad_ops_.resize(m.numFaces());
  div_ops_.resize(m.numHalfedges());
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto& t = m.face(f);
    const Vec3 p[3] = {m.position(t[0]), m.position(t[1]), m.position(t[2])};
    const Vec3& N = m.faceNormal(f);
    const double* half_cot = half_cotangents.data() + 3 * static_cast<size_t>(f);
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      grad_ops_[f][c] = N.cross(p[c2] - p[c1]);
      // cot of the angle opposite each edge leaving corner c
      div_ops_[3 * f + c] = half_cot[c2] * (p[c1] - p[c]) + half_cot[c1] * (p[c2] - p[c]);
    }
  }
  const std::vector<int>& comp = m.faceComponent();
  vertex_component_.assign(m.numVertices(), -1);
  for (int f = 0; f < m.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) vertex_component_[m.face(f)[c]] = comp[f];
  component_area_.assign(m.numComponents(), 0.0);
  for (int v = 0; v < m.numVertices(); ++v)
    if (vertex_component_[v] >= 0) component_area_[vertex_component_[v]] += mass_[v];
}

const std::vector<int>& HeatGeodesics::factorOrdering() const {
  return heat_->ordering();
}

Eigen::VectorXd HeatGeodesics::diffuse(const Eigen::VectorXd& rhs) const {
  return heat_->solve(rhs);
}

std::vector<double> HeatGeodesics::distance(const SurfacePoint& source) const {
  const Mesh& m = *mesh_;
  if (source.face < 0 || source.face >= m.numFaces())
    throw InvalidInputError("heat geodesics: source face " + std::to_string(source.face) +
                            " is out of range [0, " + std::to_string(m.numFaces()) + ")");
  const int n = m.numVertices();
  const int nf = m.numFaces();
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < 3; ++c) delta[m.face(source.face)[c]] += source.bary[c];
  const Eigen::VectorXd u = heat_->solve(delta);

  // Integrated divergence of X = -grad u / |grad u| (zero where the gradient
  // vanishes) at the vertices, face by face. The faces are always split in
  // two halves, the second accumulating into its own buffer, so that the sum
  // is the same on one thread or two.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(n), div_second = Eigen::VectorXd::Zero(n);
  auto accumulate = [&](int begin, int end, double* out) {
    for (int f = begin; f < end; ++f) {
      const auto& t = m.face(f);
      const auto& ops = grad_ops_[f];
      const Vec3 g = u[t[0]] * ops[0] + u[t[1]] * ops[1] + u[t[2]] * ops[2];
      const double len = g.norm();
      if (!(len > 0.0)) continue;
      const Vec3 X = -g / len;
      for (int c = 0; c < 3; ++c) out[t[c]] += div_ops_[3 * f + c].dot(X);
    }
  };
  const int half = nf / 2;
  if (chunkWorkers(nf, threads_, 16384) > 1) {
    std::thread second([&] { accumulate(half, nf, div_second.data()); });
    accumulate(0, half, div.data());
    second.join();
  } else {
    accumulate(0, half, div.data());
    accumulate(half, nf, div_second.data());
  }
  div += div_second;
  // L phi = -div (L positive semi-definite); project out the constant part
  // per component so the shifted system stays accurate.
  std::vector<double> sum(m.numComponents(), 0.0);
  for (int v = 0; v < n; ++v)
    if (vertex_component_[v] >= 0) sum[vertex_component_[v]] += div[v];
  Eigen::VectorXd rhs(n);
  for (int v = 0; v < n; ++v) {
    const int k = vertex_component_[v];
    rhs[v] = k >= 0 ? -(div[v] - mass_[v] * sum[k] / component_area_[k]) : 0.0;
  }
  const Eigen::VectorXd phi = poisson_->solve(rhs);

  const Vec3 x = source.position(m);
  double offset = 0;
  for (int c = 0; c < 3; ++c) {
    const int v = m.face(source.face)[c];
    offset += phi[v] - (m.position(v) - x).norm();
  }
  offset /= 3.0;
  const int src_comp = m.faceComponent()[source.face];
  std::vector<double> d(n);
  for (int v = 0; v < n; ++v)
    d[v] = vertex_component_[v] == src_comp ? std::max(0.0, phi[v] - offset)
                                            : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace vfd
