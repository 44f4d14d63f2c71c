#include "vfd/core/geodesic_heat.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

double halfCotangent(const Mesh& m, int f, int c) {
  const auto& t = m.face(f);
  const Vec3 a = m.position(t[(c + 1) % 3]) - m.position(t[c]);
  const Vec3 b = m.position(t[(c + 2) % 3]) - m.position(t[c]);
  return 0.5 * a.dot(b) / a.cross(b).norm();
}

Eigen::SparseMatrix<double> cotanLaplacian(const Mesh& mesh) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(mesh.numFaces()) * 12);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.face(f);
    for (int c = 0; c < 3; ++c) {
      const double w = halfCotangent(mesh, f, c);  // weight of the opposite edge
      const int i = t[(c + 1) % 3], j = t[(c + 2) % 3];
      trip.emplace_back(i, j, -w);
      trip.emplace_back(j, i, -w);
      trip.emplace_back(i, i, w);
      trip.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(mesh.numVertices(), mesh.numVertices());
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

Eigen::VectorXd vertexAreas(const Mesh& mesh) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(mesh.numVertices());
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) a[mesh.face(f)[c]] += mesh.faceArea(f) / 3.0;
  return a;
}

HeatGeodesics::HeatGeodesics(std::shared_ptr<const Mesh> mesh, const HeatGeodesicOptions& options)
    : mesh_(std::move(mesh)) {
  if (!mesh_ || mesh_->numFaces() == 0) throw InvalidInputError("heat geodesics: empty mesh");
  if (!(options.time_factor > 0))
    throw InvalidInputError("heat geodesics: time_factor " + std::to_string(options.time_factor) +
                            " must be positive");
  const Mesh& m = *mesh_;
  const double h = m.meanEdgeLength();
  t_ = options.time_factor * h * h;
  mass_ = vertexAreas(m);
  const Eigen::SparseMatrix<double> L = cotanLaplacian(m);
  Eigen::SparseMatrix<double> A = L * t_;
  Eigen::SparseMatrix<double> B = L;
  // The Poisson system is singular (constants per component); a shift of a
  // tiny multiple of the mass makes it definite without moving the solution
  // of a zero-mean right-hand side noticeably.
  const double shift = 1e-10;
  for (int v = 0; v < m.numVertices(); ++v) {
    A.coeffRef(v, v) += mass_[v];
    B.coeffRef(v, v) += shift * mass_[v] / (h * h);
  }
  heat_.compute(A);
  if (heat_.info() != Eigen::Success)
    throw SolverError("heat geodesics: factorising M + tL failed (degenerate mesh?)");
  poisson_.analyzePattern(B);  // same pattern as A: reuse would need a copy of the ordering
  poisson_.factorize(B);
  if (poisson_.info() != Eigen::Success)
    throw SolverError("heat geodesics: factorising the cotangent Laplacian failed");
  half_cot_.resize(m.numHalfedges());
  for (int f = 0; f < m.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) half_cot_[3 * f + c] = halfCotangent(m, f, c);
}

Eigen::VectorXd HeatGeodesics::diffuse(const Eigen::VectorXd& rhs) const { return heat_.solve(rhs); }

std::vector<double> HeatGeodesics::distance(const SurfacePoint& source) const {
  const Mesh& m = *mesh_;
  if (source.face < 0 || source.face >= m.numFaces())
    throw InvalidInputError("heat geodesics: source face " + std::to_string(source.face) +
                            " is out of range [0, " + std::to_string(m.numFaces()) + ")");
  const int n = m.numVertices();
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < 3; ++c) delta[m.face(source.face)[c]] += source.bary[c];
  const Eigen::VectorXd u = heat_.solve(delta);

  // Integrated divergence of X = -grad u / |grad u| at the vertices.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto& t = m.face(f);
    const Vec3 p[3] = {m.position(t[0]), m.position(t[1]), m.position(t[2])};
    const Vec3& N = m.faceNormal(f);
    Vec3 g = Vec3::Zero();
    for (int c = 0; c < 3; ++c) g += u[t[c]] * N.cross(p[(c + 2) % 3] - p[(c + 1) % 3]);
    const double len = g.norm();
    if (!(len > 0.0)) continue;
    const Vec3 X = -g / len;
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      // cot of the angle opposite each edge leaving corner c
      div[t[c]] += half_cot_[3 * f + c2] * (p[c1] - p[c]).dot(X) +
                   half_cot_[3 * f + c1] * (p[c2] - p[c]).dot(X);
    }
  }
  // L phi = -div (L positive semi-definite); project out the constant part
  // per component so the shifted system stays accurate.
  const std::vector<int>& comp = m.faceComponent();
  std::vector<int> vcomp(n, -1);
  for (int f = 0; f < m.numFaces(); ++f)
    for (int c = 0; c < 3; ++c) vcomp[m.face(f)[c]] = comp[f];
  std::vector<double> sum(m.numComponents(), 0.0), area(m.numComponents(), 0.0);
  for (int v = 0; v < n; ++v)
    if (vcomp[v] >= 0) {
      sum[vcomp[v]] += div[v];
      area[vcomp[v]] += mass_[v];
    }
  Eigen::VectorXd rhs(n);
  for (int v = 0; v < n; ++v)
    rhs[v] = vcomp[v] >= 0 ? -(div[v] - mass_[v] * sum[vcomp[v]] / area[vcomp[v]]) : 0.0;
  const Eigen::VectorXd phi = poisson_.solve(rhs);

  const Vec3 x = source.position(m);
  double offset = 0;
  for (int c = 0; c < 3; ++c) {
    const int v = m.face(source.face)[c];
    offset += phi[v] - (m.position(v) - x).norm();
  }
  offset /= 3.0;
  const int src_comp = comp[source.face];
  std::vector<double> d(n);
  for (int v = 0; v < n; ++v)
    d[v] = vcomp[v] == src_comp ? std::max(0.0, phi[v] - offset)
                                : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace vfd
