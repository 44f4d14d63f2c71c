#include "vfd/core/analysis/singularities.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "vfd/core/analysis/surface_singularity.hpp"
#include "vfd/core/field/face_quantities.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

std::array<std::complex<double>, 2> eigenvalues2(const Mat2& m) {
  const double half_tr = 0.5 * (m(0, 0) + m(1, 1));
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  // Discriminant from the difference form (a-d)^2/4 + bc: no cancellation for
  // well-separated real roots.
  const double hd = 0.5 * (m(0, 0) - m(1, 1));
  const double disc = hd * hd + m(0, 1) * m(1, 0);
  if (disc >= 0) {
    const double s = std::sqrt(disc);
    const double q = half_tr >= 0 ? half_tr + s : half_tr - s;
    double other = q != 0.0 ? det / q : 0.0;
    double a = q, b = other;
    if (a < b) std::swap(a, b);
    return {std::complex<double>(a, 0), std::complex<double>(b, 0)};
  }
  const double s = std::sqrt(-disc);
  return {std::complex<double>(half_tr, s), std::complex<double>(half_tr, -s)};
}

Vec2 eigenvector2(const Mat2& m, double lambda) {
  const Vec2 u(m(0, 1), lambda - m(0, 0));
  const Vec2 w(lambda - m(1, 1), m(1, 0));
  const Vec2& v = u.squaredNorm() >= w.squaredNorm() ? u : w;
  if (v.squaredNorm() == 0.0) return Vec2(1, 0);
  return v.normalized();
}

SingularityType classifyJacobian(const Mat2& j, const SingularityOptions& options) {
  const double fro2 = j.squaredNorm();
  if (!(fro2 > 0.0)) return SingularityType::Degenerate;
  const double det = j.determinant();
  const double smax2 = 0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4 * det * det)));
  const double smin = std::abs(det) / std::sqrt(smax2);
  if (smin <= options.degenerate_tolerance * std::sqrt(smax2)) return SingularityType::Degenerate;
  const auto ev = eigenvalues2(j);
  // A double real eigenvalue (an isotropic node) turns complex under the
  // slightest rounding: imaginary parts within node_tolerance count as zero.
  if (std::abs(ev[0].imag()) <= options.node_tolerance * std::abs(ev[0])) {
    if (ev[1].real() > 0) return SingularityType::Source;
    if (ev[0].real() < 0) return SingularityType::Sink;
    return SingularityType::Saddle;
  }
  if (std::abs(ev[0].real()) <= options.center_tolerance * std::abs(ev[0]))
    return j(1, 0) > j(0, 1) ? SingularityType::CcwCenter : SingularityType::CwCenter;
  return ev[0].real() > 0 ? SingularityType::RepellingFocus : SingularityType::AttractingFocus;
}

Singularity makeSingularity(const VectorField& field, int f, const Vec2& x, int index,
                            const SingularityOptions& options) {
  const Mesh& m = field.mesh();
  Singularity s;
  s.index = index;
  s.point.face = f;
  Vec3 b = barycentricOf(m, f, x).cwiseMax(0.0);
  s.point.bary = b / b.sum();
  s.position = s.point.position(m);
  int at = -1;  // corner at a non-Euclidean vertex, if the point is there
  for (int c = 0; c < 3; ++c)
    if (!m.isEuclidean(m.face(f)[c]) && s.point.bary[c] >= 1.0 - options.vertex_tolerance) at = c;
  Mat2 vertex_j = Mat2::Zero();
  if (at >= 0) {
    // Vertex frame -> face frame along the corner's first edge (rotation).
    vertex_j = vertexJacobian(field, m.face(f)[at]);
    Mat2 rot;
    const double cs = m.cornerTransportCos(f, at), sn = m.cornerTransportSin(f, at);
    rot << cs, -sn, sn, cs;
    s.jacobian = rot * vertex_j * rot.transpose();
  } else {
    s.jacobian = faceJacobian(field, f, s.point.local(m));
  }
  s.type = classifyJacobian(s.jacobian, options);
  const auto ev = eigenvalues2(s.jacobian);
  s.eigenvalues[0] = ev[0];
  s.eigenvalues[1] = ev[1];
  if (s.type == SingularityType::Saddle) {
    if (at >= 0) {  // the eigen-directions as rays on the surface
      const int v = m.face(f)[at];
      s.outgoing = vertexTangentToSurface(m, v, eigenvector2(vertex_j, ev[0].real()));
      s.incoming = vertexTangentToSurface(m, v, eigenvector2(vertex_j, ev[1].real()));
    } else {
      const Frame& fr = m.faceFrame(f);
      s.outgoing = fr.toWorld(eigenvector2(s.jacobian, ev[0].real()));
      s.incoming = fr.toWorld(eigenvector2(s.jacobian, ev[1].real()));
    }
  }
  return s;
}

Vec2 faceZero(const VectorField& field, int f) {
  const Mesh& m = field.mesh();
  if (!m.isLinearFace(f)) return locateSingularityNonlinear(field, f);
  const AffineForm af = field.affine(f);
  const double det = af.matrix.determinant();
  Vec2 x;
  if (std::abs(det) > 1e-14 * af.matrix.squaredNorm()) {
    x = -af.matrix.inverse() * af.offset;
  } else {
    const Vec2 c = (m.cornerLocal(f, 0) + m.cornerLocal(f, 1) + m.cornerLocal(f, 2)) / 3.0;
    Eigen::JacobiSVD<Mat2> svd(af.matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-9);
    x = c - svd.solve(af.matrix * c + af.offset);
  }
  return clampToFace(m, f, x);
}

namespace {

// faceIndex(field, f), skipping linear faces whose three corner values lie
// strictly in an open half-plane (index 0 by construction).
int filteredFaceIndex(const VectorField& field, int f) {
  const Mesh& m = field.mesh();
  if (m.isLinearFace(f)) {
    const auto& t = m.face(f);
    const Vec2 &a0 = field.value(t[0]), &a1 = field.value(t[1]), &a2 = field.value(t[2]);
    // Corner transports are rotations; on a planar mesh exactly zero.
    // The half-plane test is invariant under one common rotation but
    // not under different ones, so use the transported values.
    const bool plain = m.cornerTransport(f, 0) == 0.0 && m.cornerTransport(f, 1) == 0.0 &&
                       m.cornerTransport(f, 2) == 0.0;
    const Vec2 b0 = plain ? a0 : field.transported(f, 0, 0.0);
    const Vec2 b1 = plain ? a1 : field.transported(f, 1, 0.0);
    const Vec2 b2 = plain ? a2 : field.transported(f, 2, 0.0);
    const Vec2 s = b0 + b1 + b2;
    if (s.dot(b0) > 0 && s.dot(b1) > 0 && s.dot(b2) > 0) return 0;
  }
  return faceIndex(field, f);
}

}  // namespace

PoincareIndexResult fastPoincareIndices(const VectorField& field, int threads) {
  const Mesh& m = field.mesh();
  const int nf = m.numFaces();
  PoincareIndexResult res;
  res.face_index.assign(nf, 0);
  const int workers = chunkWorkers(nf, threads);
  std::vector<std::vector<int>> found(workers);
  parallelChunks(
      nf, workers,
      [&](long long begin, long long end, int w) {
        for (long long fl = begin; fl < end; ++fl) {
          const int f = static_cast<int>(fl);
          const int idx = filteredFaceIndex(field, f);
          if (idx != 0) {
            res.face_index[f] = idx;
            found[w].push_back(f);
          }
        }
      },
      1);
  for (const auto& v : found)
    for (int f : v) {
      res.singular_faces.push_back(f);
      res.index_sum += res.face_index[f];
    }
  return res;
}

std::vector<Singularity> findSingularities(const VectorField& field,
                                           const SingularityOptions& options) {
  const PoincareIndexResult idx = fastPoincareIndices(field, options.threads);
  std::vector<Singularity> out;
  out.reserve(idx.singular_faces.size());
  for (int f : idx.singular_faces) {
    out.push_back(makeSingularity(field, f, faceZero(field, f), idx.face_index[f], options));
    out.back().id = static_cast<int>(out.size()) - 1;
  }
  return out;
}

std::vector<int> changedVertices(const VectorField& before, const VectorField& after) {
  if (before.size() != after.size())
    throw InvalidInputError("changedVertices: the fields have different sizes");
  std::vector<int> out;
  for (int v = 0; v < before.size(); ++v) {
    const Vec2 &a = before.value(v), &b = after.value(v);
    // Bitwise: -0.0 and 0.0 may take different branches downstream.
    if (std::memcmp(a.data(), b.data(), sizeof(double) * 2) != 0) out.push_back(v);
  }
  return out;
}

std::vector<Singularity> updateSingularities(const VectorField& field,
                                             const std::vector<Singularity>& previous,
                                             std::span<const int> changed_vertices,
                                             const SingularityOptions& options) {
  const Mesh& m = field.mesh();
  if (changed_vertices.empty()) return previous;
  // A face's singularity depends on its corner values, and at a
  // non-Euclidean corner on that vertex's 1-ring (vertexJacobian): the faces
  // around every vertex that shares a face with a changed vertex.
  std::vector<char> seen(m.numVertices(), 0);
  std::vector<int> near;
  auto add = [&](int u) {
    if (!seen[u]) {
      seen[u] = 1;
      near.push_back(u);
    }
  };
  for (int v : changed_vertices) {
    if (v < 0 || v >= m.numVertices())
      throw InvalidInputError("updateSingularities: vertex " + std::to_string(v) +
                              " is not on the mesh");
    add(v);
    for (int h : m.outgoing(v))
      for (int u : m.face(Mesh::faceOf(h))) add(u);
  }
  std::vector<int> dirty;
  for (int v : near)
    for (int h : m.outgoing(v)) dirty.push_back(Mesh::faceOf(h));
  std::sort(dirty.begin(), dirty.end());
  dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
  // Merge in face order: kept singularities outside the dirty faces, fresh
  // ones inside, numbered as findSingularities numbers them.
  std::vector<Singularity> out;
  out.reserve(previous.size() + 4);
  std::size_t k = 0;
  auto keepBefore = [&](int face) {
    for (; k < previous.size() && previous[k].point.face < face; ++k)
      if (!std::binary_search(dirty.begin(), dirty.end(), previous[k].point.face))
        out.push_back(previous[k]);
  };
  for (int f : dirty) {
    keepBefore(f);
    const int idx = filteredFaceIndex(field, f);
    if (idx != 0) out.push_back(makeSingularity(field, f, faceZero(field, f), idx, options));
  }
  keepBefore(m.numFaces());
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

}  // namespace vfd
