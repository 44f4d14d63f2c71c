#include "vfd/core/polar_extension.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "vfd/core/smoothing.hpp"

namespace vfd {

std::optional<VectorField> polarExtension(const VectorField& field, const FaceRegion& region,
                                          const Vec3& pole) {
  const Mesh& m = field.mesh();
  const std::vector<int> free = interiorVertices(m, region);
  const auto loops = regionBoundaryLoops(m, region);
  if (free.empty() || loops.empty() || loops.size() > 2) return std::nullopt;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Unit radial direction about the pole at v, in v's frame (zero when the
  // tangent part vanishes).
  auto radial = [&](int v) -> Vec2 {
    const Vec2 d = m.vertexFrame(v).toLocal(m.position(v) - pole);
    const double n = d.norm();
    return n > 1e-12 * m.meanEdgeLength() ? Vec2(d / n) : Vec2::Zero();
  };
  auto relativeAngle = [&](const Vec2& w, const Vec2& r) {
    return std::atan2(r.x() * w.y() - r.y() * w.x(), r.dot(w));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> angle(m.numVertices(), nan), length(m.numVertices(), nan);
  std::vector<double> loop_mean;
  for (const auto& loop : loops) {
    double unwrapped = 0, prev = 0, sum = 0;
    for (size_t k = 0; k <= loop.size(); ++k) {
      const int v = m.tail(loop[k % loop.size()]);
      const Vec2& w = field.value(v);
      const Vec2 r = radial(v);
      if (w.squaredNorm() == 0.0 || r.squaredNorm() == 0.0) return std::nullopt;
      const double a = relativeAngle(w, r);
      unwrapped = k == 0 ? a : unwrapped + std::remainder(a - prev, kTwoPi);
      prev = a;
      if (k == loop.size()) {
        if (std::abs(unwrapped - angle[v]) > 1.0) return std::nullopt;  // the angle winds
        break;
      }
      if (!std::isnan(angle[v])) return std::nullopt;  // the loop visits a vertex twice
      angle[v] = unwrapped;
      length[v] = w.norm();
      sum += unwrapped;
    }
    loop_mean.push_back(sum / static_cast<double>(loop.size()));
  }
  if (loops.size() == 2) {
    const double shift = kTwoPi * std::round((loop_mean[0] - loop_mean[1]) / kTwoPi);
    for (int h : loops[1]) angle[m.tail(h)] += shift;
  }
  // x_i - sum_j w_ij x_j = 0 on the interior vertices, the fixed neighbours
  // on the right-hand side.
  std::vector<int> slot(m.numVertices(), -1);
  for (size_t i = 0; i < free.size(); ++i) slot[free[i]] = static_cast<int>(i);
  const int n = static_cast<int>(free.size());
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 1.0);
    for (const auto& [j, w] : meanValueWeights(m, free[i])) {
      if (slot[j] >= 0) {
        entries.emplace_back(i, slot[j], -w);
      } else {
        if (std::isnan(angle[j])) return std::nullopt;  // not on a boundary loop
        rhs(i, 0) += w * angle[j];
        rhs(i, 1) += w * length[j];
      }
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  if (lu.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixX2d x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) return std::nullopt;
  VectorField out = field;
  for (int i = 0; i < n; ++i) {
    const Vec2 r = radial(free[i]);
    if (r.squaredNorm() == 0.0) return std::nullopt;
    const double c = std::cos(x(i, 0)), s = std::sin(x(i, 0));
    out.setValue(free[i], x(i, 1) * Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y()));
  }
  return out;
}

}  // namespace vfd
