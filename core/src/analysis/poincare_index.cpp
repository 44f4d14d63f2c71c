#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/utilities/rotation.hpp"

#include <cmath>
#include <numbers>

namespace vfd {

namespace {

// Direction used for an exactly-zero vertex value: the symbolic perturbation
// W = eps * e1 of the vertex frame.
const Vec2 kPerturbation(1.0, 0.0);

Vec2 cornerValueOrPerturbation(const VectorField& field, int f, int c, double beta) {
  const int v = field.mesh().face(f)[c];
  const Vec2& w = field.value(v);
  if (w.x() == 0.0 && w.y() == 0.0) return field.transportedVector(f, c, kPerturbation, beta);
  return field.transported(f, c, beta);
}

// Angle swept by the linear interpolation from the tail to the head of
// half-edge h, in the frame of h's face. An exactly antiparallel pair (zero on
// the edge) is broken by vertex ids so the twin gets the opposite sign.
double halfedgeSweep(const VectorField& field, int h) {
  const Mesh& m = field.mesh();
  const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h), c1 = (c + 1) % 3;
  const Vec2 a = cornerValueOrPerturbation(field, f, c, 0.0);
  const Vec2 b = cornerValueOrPerturbation(field, f, c1, m.cornerAngle(f, c1));
  const double cr = a.x() * b.y() - a.y() * b.x();
  const double dt = a.dot(b);
  if (cr == 0.0 && dt < 0.0) return m.tail(h) < m.head(h) ? std::numbers::pi : -std::numbers::pi;
  return std::atan2(cr, dt);
}

bool nullFace(const VectorField& field, int f) {
  const auto& t = field.mesh().face(f);
  for (int c = 0; c < 3; ++c) {
    const Vec2& w = field.value(t[c]);
    if (w.x() != 0.0 || w.y() != 0.0) return false;
  }
  return true;
}

double cornerTurn(const Mesh& m, int f) {
  double turn = 0;
  for (int c = 0; c < 3; ++c) {
    const double r = m.angleScale(m.face(f)[c]);
    if (r != 1.0) turn -= m.cornerAngle(f, c) * (1.0 - 1.0 / r);
  }
  return turn;
}

// Sweep of half-edge h using the edge's canonical half-edge (computed once).
double sweepOf(const Mesh& m, const std::vector<double>& edge_sweep, int h) {
  const int e = m.edgeOf(h);
  return m.edgeHalfedge(e) == h ? edge_sweep[e] : -edge_sweep[e];
}
}  // namespace

PoincareIndexResult poincareIndices(const VectorField& field) {
  const Mesh& m = field.mesh();
  std::vector<double> edge_sweep(m.numEdges());
  for (int e = 0; e < m.numEdges(); ++e) edge_sweep[e] = halfedgeSweep(field, m.edgeHalfedge(e));
  PoincareIndexResult res;
  res.face_index.assign(m.numFaces(), 0);
  for (int f = 0; f < m.numFaces(); ++f) {
    if (nullFace(field, f)) continue;
    double total = cornerTurn(m, f);
    for (int c = 0; c < 3; ++c) total += sweepOf(m, edge_sweep, 3 * f + c);
    const int idx = static_cast<int>(std::lround(total / kTwoPi));
    res.face_index[f] = idx;
    if (idx != 0) {
      res.singular_faces.push_back(f);
      res.index_sum += idx;
    }
  }
  return res;
}

int faceIndex(const VectorField& field, int f) {
  const Mesh& m = field.mesh();
  if (nullFace(field, f)) return 0;
  double total = cornerTurn(m, f);
  for (int c = 0; c < 3; ++c) {
    const int h = 3 * f + c;
    const int e = m.edgeOf(h);
    const int canon = m.edgeHalfedge(e);
    total += canon == h ? halfedgeSweep(field, h) : -halfedgeSweep(field, canon);
  }
  return static_cast<int>(std::lround(total / kTwoPi));
}

int boundaryWinding(const VectorField& field) {
  const Mesh& m = field.mesh();
  double total = 0;
  for (int h = 0; h < m.numHalfedges(); ++h)
    if (m.twin(h) < 0) total += halfedgeSweep(field, h);
  return static_cast<int>(std::lround(total / kTwoPi));
}

}  // namespace vfd
