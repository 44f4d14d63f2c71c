#include "vfd/core/smoothing.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

std::vector<std::pair<int, double>> meanValueWeights(const Mesh& mesh, int v) {
  if (v < 0 || v >= mesh.numVertices() || mesh.isBoundaryVertex(v) || mesh.outgoing(v).empty())
    throw InvalidInputError("mean-value weights: vertex " + std::to_string(v) +
                            " is not an interior vertex");
  const auto& fan = mesh.outgoing(v);
  const size_t n = fan.size();
  std::vector<std::pair<int, double>> w(n);
  const Vec3& p = mesh.position(v);
  std::vector<double> inv_len(n);
  for (size_t k = 0; k < n; ++k) {
    w[k].first = mesh.head(fan[k]);
    inv_len[k] = 1.0 / (mesh.position(w[k].first) - p).norm();
  }
  // The face of fan[k] spans neighbours k and k+1 (ccw fan of an interior
  // vertex); its corner angle at v contributes to both.
  double sum = 0;
  for (size_t k = 0; k < n; ++k) {
    const int h = fan[k];
    const double t = std::tan(0.5 * mesh.cornerAngle(Mesh::faceOf(h), Mesh::cornerOf(h)));
    const size_t k1 = (k + 1) % n;
    w[k].second += t * inv_len[k];
    w[k1].second += t * inv_len[k1];
    sum += t * (inv_len[k] + inv_len[k1]);
  }
  for (auto& e : w) e.second /= sum;
  return w;
}

namespace {

// Angle that carries a vector from the frame of head(h) into the frame of
// tail(h) keeping its angle to the edge (discrete parallel transport).
double edgeTransport(const Mesh& mesh, int h) {
  return mesh.halfedgeAngle(h) + std::numbers::pi - mesh.halfedgeAngle(mesh.twin(h));
}

template <class Scalar, class Transport>
void buildSystem(const Mesh& mesh, const std::vector<int>& free, const std::vector<int>& slot,
                 Transport transport, Eigen::SparseMatrix<Scalar>& A,
                 Eigen::SparseMatrix<Scalar>& B) {
  using Trip = Eigen::Triplet<Scalar>;
  std::vector<Trip> a, b;
  a.reserve(free.size() * 7);
  b.reserve(free.size() * 2);
  for (size_t r = 0; r < free.size(); ++r) {
    const int v = free[r];
    a.emplace_back(static_cast<int>(r), static_cast<int>(r), Scalar(1));
    const auto w = meanValueWeights(mesh, v);
    const auto& fan = mesh.outgoing(v);
    for (size_t k = 0; k < w.size(); ++k) {
      const auto [j, wj] = w[k];
      const Scalar c = transport(fan[k]) * wj;
      if (slot[j] >= 0)
        a.emplace_back(static_cast<int>(r), slot[j], -c);
      else
        b.emplace_back(static_cast<int>(r), j, c);
    }
  }
  A.resize(static_cast<int>(free.size()), static_cast<int>(free.size()));
  A.setFromTriplets(a.begin(), a.end());
  B.resize(static_cast<int>(free.size()), mesh.numVertices());
  B.setFromTriplets(b.begin(), b.end());
}

}  // namespace

RegionSmoother::RegionSmoother(std::shared_ptr<const Mesh> mesh, const FaceRegion& region)
    : mesh_(std::move(mesh)), region_(region) {
  const Mesh& m = *mesh_;
  if (region.numMeshFaces() != m.numFaces())
    throw InvalidInputError("smoothing: region of " + std::to_string(region.numMeshFaces()) +
                            " faces for a mesh of " + std::to_string(m.numFaces()));
  free_ = interiorVertices(m, region);
  slot_.assign(m.numVertices(), -1);
  for (size_t i = 0; i < free_.size(); ++i) slot_[free_[i]] = static_cast<int>(i);
  planar_ = m.isPlanar();
  if (free_.empty()) return;
  if (planar_) {
    Eigen::SparseMatrix<double> A;
    buildSystem<double>(m, free_, slot_, [](int) { return 1.0; }, A, fixed_real_);
    lu_real_.analyzePattern(A);
    lu_real_.factorize(A);
    if (lu_real_.info() != Eigen::Success)
      throw SolverError("smoothing: sparse LU factorisation failed on " +
                        std::to_string(free_.size()) + " vertices: " + lu_real_.lastErrorMessage());
  } else {
    Eigen::SparseMatrix<std::complex<double>> A;
    buildSystem<std::complex<double>>(
        m, free_, slot_, [&m](int h) { return std::polar(1.0, edgeTransport(m, h)); }, A,
        fixed_complex_);
    lu_complex_.analyzePattern(A);
    lu_complex_.factorize(A);
    if (lu_complex_.info() != Eigen::Success)
      throw SolverError("smoothing: sparse LU factorisation failed on " +
                        std::to_string(free_.size()) +
                        " vertices: " + lu_complex_.lastErrorMessage());
  }
}

VectorField RegionSmoother::smooth(const VectorField& field) const {
  if (field.size() != mesh_->numVertices())
    throw InvalidInputError("smoothing: field of " + std::to_string(field.size()) +
                            " values for a region of a mesh of " +
                            std::to_string(mesh_->numVertices()) + " vertices");
  VectorField out = field;
  if (free_.empty()) return out;
  const int nv = mesh_->numVertices();
  if (planar_) {
    Eigen::MatrixX2d all(nv, 2);
    for (int v = 0; v < nv; ++v) all.row(v) = field.value(v).transpose();
    const Eigen::MatrixX2d rhs = fixed_real_ * all;
    const Eigen::MatrixX2d x = lu_real_.solve(rhs);
    if (lu_real_.info() != Eigen::Success) throw SolverError("smoothing: sparse LU solve failed");
    for (size_t i = 0; i < free_.size(); ++i) out.setValue(free_[i], x.row(i).transpose());
  } else {
    Eigen::VectorXcd all(nv);
    for (int v = 0; v < nv; ++v) all[v] = {field.value(v).x(), field.value(v).y()};
    const Eigen::VectorXcd rhs = fixed_complex_ * all;
    const Eigen::VectorXcd x = lu_complex_.solve(rhs);
    if (lu_complex_.info() != Eigen::Success)
      throw SolverError("smoothing: sparse LU solve failed");
    for (size_t i = 0; i < free_.size(); ++i)
      out.setValue(free_[i], Vec2(x[i].real(), x[i].imag()));
  }
  return out;
}

std::optional<VectorField> RegionSmoother::smoothPolar(const VectorField& field,
                                                       std::optional<Vec3> pole) const {
  if (!planar_ || free_.empty() || field.size() != mesh_->numVertices()) return std::nullopt;
  const Mesh& m = *mesh_;
  const auto loops = regionBoundaryLoops(m, region_);
  if (loops.empty() || loops.size() > (pole ? 2u : 1u)) return std::nullopt;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Angle about the pole at vertex v (0 without a pole).
  auto poleAngle = [&](int v) {
    if (!pole) return 0.0;
    const Vec2 d = m.vertexFrame(v).toLocal(m.position(v) - *pole);
    return std::atan2(d.y(), d.x());
  };
  const int nv = m.numVertices();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixX2d polar = Eigen::MatrixX2d::Constant(nv, 2, nan);  // angle, length
  std::vector<double> loop_mean;
  for (const auto& loop : loops) {
    double angle = 0, prev = 0, sum = 0;
    for (size_t k = 0; k <= loop.size(); ++k) {
      const int v = m.tail(loop[k % loop.size()]);
      const Vec2& w = field.value(v);
      if (w.x() == 0.0 && w.y() == 0.0) return std::nullopt;
      const double a = std::atan2(w.y(), w.x()) - poleAngle(v);
      angle = k == 0 ? a : angle + std::remainder(a - prev, kTwoPi);
      prev = a;
      if (k == loop.size()) {
        if (std::abs(angle - polar(v, 0)) > 1.0) return std::nullopt;  // winding is not 0
        break;
      }
      if (!std::isnan(polar(v, 0))) return std::nullopt;  // the loop visits a vertex twice
      polar(v, 0) = angle;
      polar(v, 1) = w.norm();
      sum += angle;
    }
    loop_mean.push_back(sum / static_cast<double>(loop.size()));
  }
  if (loops.size() == 2) {
    // The second loop's branch: the one whose mean angle is nearest the
    // first's (the least twist across the ring).
    const double shift = kTwoPi * std::round((loop_mean[0] - loop_mean[1]) / kTwoPi);
    for (int h : loops[1]) polar(m.tail(h), 0) += shift;
  }
  const Eigen::MatrixX2d rhs = fixed_real_ * polar;
  if (!rhs.allFinite()) return std::nullopt;
  const Eigen::MatrixX2d x = lu_real_.solve(rhs);
  if (lu_real_.info() != Eigen::Success) return std::nullopt;
  VectorField out = field;
  for (size_t i = 0; i < free_.size(); ++i) {
    const double a = x(i, 0) + poleAngle(free_[i]);
    out.setValue(free_[i], x(i, 1) * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

}  // namespace vfd
