#include "vfd/core/field/smoothest_field.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>

#include "vfd/core/mesh/corner_transport.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

namespace {

// One element's support: its face's corners (ring 0), their neighbours
// (ring 1: the hard ring) and support_rings further rings, with the element's
// own field at each in the vertex frames.
struct ElementSupport {
  std::vector<int> vertices;
  std::vector<int> ring;
  int rings = 0;                 // the outermost ring kept
  std::vector<Vec2> coords;      // unfolded position relative to the element
  std::vector<double> tau;       // rotation from the element's frame into the vertex frame
  std::vector<Vec2> field;       // scaled: magnitude <= 1 on the support
  std::vector<int> outer_faces;  // faces around the outermost ring's vertices
};

// Unfolds the rings around element e breadth first (the discrete exponential
// map: each vertex's coordinates and transport from its first-found
// neighbour), exactly Eq. 10's corner transport on the element's own face.
ElementSupport elementSupport(const Mesh& m, const SurfaceElement& e, int rings) {
  ElementSupport s;
  const int f = e.at.face;
  const Vec2 p = e.at.local(m);
  std::vector<Vec2>& coords = s.coords;
  std::vector<double>& tau = s.tau;
  s.rings = rings;
  auto slot = [&](int v) {
    const auto it = std::find(s.vertices.begin(), s.vertices.end(), v);
    return it == s.vertices.end() ? -1 : static_cast<int>(it - s.vertices.begin());
  };
  for (int c = 0; c < 3; ++c) {
    const int v = m.face(f)[c];
    s.vertices.push_back(v);
    s.ring.push_back(0);
    coords.push_back(m.cornerLocal(f, c) - p);
    tau.push_back(-cornerRotation(m, f, c, cornerRayAngle(m, f, c, p)));
  }
  size_t begin = 0;
  for (int r = 1; r <= rings; ++r) {
    const size_t end = s.vertices.size();
    for (size_t i = begin; i < end; ++i) {
      const int v = s.vertices[i];
      for (int h : m.outgoing(v)) {
        const int w = m.head(h);
        const int back = m.twin(h);
        if (back < 0 || slot(w) >= 0) continue;
        const double a = m.halfedgeAngle(h);
        const double len = (m.position(w) - m.position(v)).norm();
        const double dir = a - tau[i];
        s.vertices.push_back(w);
        s.ring.push_back(r);
        coords.push_back(coords[i] + len * Vec2(std::cos(dir), std::sin(dir)));
        tau.push_back(tau[i] + m.halfedgeAngle(back) + std::numbers::pi - a);
      }
    }
    begin = end;
  }
  return s;
}

// Keeps the rings up to `rings` and evaluates the element's field there,
// scaled to magnitude 1 at the farthest vertex kept.
void finishSupport(const Mesh& m, const SurfaceElement& e, int rings, ElementSupport& s) {
  size_t keep = 0;
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    if (s.ring[i] > rings) continue;
    s.vertices[keep] = s.vertices[i];
    s.ring[keep] = s.ring[i];
    s.coords[keep] = s.coords[i];
    s.tau[keep] = s.tau[i];
    ++keep;
  }
  s.vertices.resize(keep);
  s.ring.resize(keep);
  s.coords.resize(keep);
  s.tau.resize(keep);
  s.rings = rings;
  const std::vector<Vec2>& coords = s.coords;
  const std::vector<double>& tau = s.tau;
  for (size_t i = 0; i < s.vertices.size(); ++i)
    if (s.ring[i] == s.ring.back())
      for (int h : m.outgoing(s.vertices[i])) s.outer_faces.push_back(Mesh::faceOf(h));
  std::sort(s.outer_faces.begin(), s.outer_faces.end());
  s.outer_faces.erase(std::unique(s.outer_faces.begin(), s.outer_faces.end()), s.outer_faces.end());
  double largest = 0;
  s.field.resize(s.vertices.size());
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    const Vec2 local = e.regular ? Vec2(e.vector) : Vec2(e.matrix * coords[i]);
    s.field[i] = rotationMatrix(tau[i]) * local;
    largest = std::max(largest, local.norm());
  }
  if (largest > 0)
    for (Vec2& w : s.field) w /= largest;
}

// Supports of different elements must not overlap (a vertex in two would
// be pulled towards two fields): where they would, both are cut to the
// rings before the shared vertex, never below the hard ring.
void separateSupports(const Mesh& m, const std::vector<SurfaceElement>& elements,
                      std::vector<ElementSupport>& supports) {
  const size_t k = supports.size();
  std::vector<int> limit(k);
  for (size_t i = 0; i < k; ++i) limit[i] = supports[i].rings;
  std::vector<std::vector<std::pair<int, int>>> at(m.numVertices());  // (element, ring)
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < supports[i].vertices.size(); ++j)
      at[supports[i].vertices[j]].emplace_back(static_cast<int>(i), supports[i].ring[j]);
  for (const auto& list : at)
    for (size_t a = 0; a < list.size(); ++a)
      for (size_t b = a + 1; b < list.size(); ++b) {
        if (list[a].first == list[b].first) continue;
        const int cut = std::max(1, std::min(list[a].second, list[b].second) - 1);
        limit[list[a].first] = std::min(limit[list[a].first], cut);
        limit[list[b].first] = std::min(limit[list[b].first], cut);
      }
  for (size_t i = 0; i < k; ++i) finishSupport(m, elements[i], limit[i], supports[i]);
}

std::complex<double> asComplex(const Vec2& v) {
  return {v.x(), v.y()};
}

// Circular mean of the angle from the element's field to the given values
// on the support (ring >= 1: the corners of the element face are nearest
// the zero, where directions say least).
double phaseOffset(const ElementSupport& s, const std::vector<Vec2>& values) {
  std::complex<double> acc = 0;
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    if (s.ring[i] == 0) continue;
    const std::complex<double> a = asComplex(values[s.vertices[i]]);
    const std::complex<double> b = asComplex(s.field[i]);
    if (std::abs(a) == 0 || std::abs(b) == 0) continue;
    acc += (a / std::abs(a)) * std::conj(b / std::abs(b));
  }
  return std::abs(acc) > 0 ? std::arg(acc) : 0.0;
}

// The mean of the dual-tree paths from `from` to each of `faces`, with the
// given sign: a twist of it rotates the field uniformly inside the ring of
// faces (a point constraint would twist it logarithmically about one face).
void addMeanPath(const TrivialConnectionSolver& solver, int from, const std::vector<int>& faces,
                 double sign, DualChain& chain) {
  const double w = sign / static_cast<double>(faces.size());
  for (int g : faces)
    for (int h : solver.treePath(from, g)) chain.emplace_back(h, w);
}

// Whether element i's support still shares a vertex with an earlier one's
// after separateSupports (which never cuts below the hard ring): their hard
// rings overlap, the elements are within about two rings of each other.
bool supportsTouch(const std::vector<ElementSupport>& supports, size_t i) {
  for (size_t j = 0; j < i; ++j)
    for (int v : supports[i].vertices)
      if (std::find(supports[j].vertices.begin(), supports[j].vertices.end(), v) !=
          supports[j].vertices.end())
        return true;
  return false;
}

std::vector<int> sortedFaces(std::vector<int> faces) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

}  // namespace

SmoothestDesigner::SmoothestDesigner(std::shared_ptr<const Mesh> mesh,
                                     const SmoothestOptions& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (options.support_rings < 0)
    throw InvalidInputError("smoothest: support_rings " + std::to_string(options.support_rings) +
                            " must be 0 or more");
  TrivialConnectionOptions connection = options.connection;
  if (connection.threads == 0) connection.threads = options.threads;
  solver_ = std::make_unique<TrivialConnectionSolver>(mesh_, connection);
  const Mesh& m = *mesh_;
  // Eq. 10's corner transport at each corner's mid ray, face to vertex frame.
  corner_to_vertex_.resize(m.numHalfedges());
  for (int h = 0; h < m.numHalfedges(); ++h) {
    const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
    const double a = -cornerRotation(m, f, c, 0.5 * m.cornerAngle(f, c));
    corner_to_vertex_[h] = Vec2(std::cos(a), std::sin(a));
  }
  // The dual tree's entries by face: parent, edge, sign, Levi-Civita angle.
  tree_parent_.assign(m.numFaces(), -1);
  tree_edge_.assign(m.numFaces(), -1);
  tree_sign_.assign(m.numFaces(), 0.0);
  tree_levi_civita_.assign(m.numFaces(), 0.0);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int h = solver_->treeEntry(f);
    if (h < 0) continue;
    const int e = m.edgeOf(h);
    tree_parent_[f] = Mesh::faceOf(h);
    tree_edge_[f] = e;
    tree_sign_[f] = m.edgeHalfedge(e) == h ? 1.0 : -1.0;
    tree_levi_civita_[f] = solver_->leviCivita(h);
  }
}

SmoothestDesigner::~SmoothestDesigner() = default;

SmoothestResult SmoothestDesigner::design(const std::vector<SurfaceElement>& elements,
                                          const SmoothestResult* previous) const {
  const Mesh& m = *mesh_;
  const int n = m.numVertices(), nf = m.numFaces();
  SmoothestResult out;

  // 1. The singularity set.
  IndexPrescription prescription;
  std::vector<int> source_vertices;
  std::vector<int> sums(solver_->componentEuler().size(), 0);
  for (size_t i = 0; i < elements.size(); ++i) {
    const SurfaceElement& e = elements[i];
    if (e.at.face < 0 || e.at.face >= nf)
      throw InvalidInputError("smoothest: element " + std::to_string(i) + " has face " +
                              std::to_string(e.at.face) + " outside the mesh");
    {
      int nearest = 0;
      for (int c = 1; c < 3; ++c)
        if (e.at.bary[c] > e.at.bary[nearest]) nearest = c;
      source_vertices.push_back(m.face(e.at.face)[nearest]);
    }
    out.element_points.push_back(e.at.position(m));
    int vertex = -1;
    if (!e.regular) {
      const double det = e.matrix.determinant();
      if (!std::isfinite(det) || det == 0.0)
        throw InvalidInputError("smoothest: element " + std::to_string(i) +
                                " has a singular matrix (det 0)");
      const int k = det > 0 ? 1 : -1;
      double best = -1;
      for (int c = 0; c < 3; ++c) {
        const int v = m.face(e.at.face)[c];
        if (!m.isBoundaryVertex(v) && e.at.bary[c] > best) best = e.at.bary[c], vertex = v;
      }
      if (vertex >= 0) {
        prescription.vertex_index.emplace_back(vertex, k);
        sums[m.faceComponent()[e.at.face]] += k;
      }
    }
    out.element_vertices.push_back(vertex);
  }
  // A drag keeps the forced singularities of the previous field while every
  // element moved less than a quarter of its distance to each of them.
  bool reuse = previous != nullptr && previous->element_points.size() == elements.size();
  for (size_t i = 0; reuse && i < elements.size(); ++i) {
    const Vec3 now = elements[i].at.position(m);
    const double moved = (now - previous->element_points[i]).norm();
    for (int v : previous->forced_vertices)
      if (moved >= 0.25 * (m.position(v) - previous->element_points[i]).norm()) reuse = false;
  }
  if (reuse) {
    std::vector<int> wanted(sums.size(), 0), kept(sums.size(), 0);
    for (size_t c = 0; c < sums.size(); ++c)
      if (solver_->componentClosed()[c]) wanted[c] = solver_->componentEuler()[c] - sums[c];
    for (size_t t = 0; t < previous->forced_vertices.size(); ++t) {
      const int v = previous->forced_vertices[t];
      kept[m.faceComponent()[Mesh::faceOf(m.outgoing(v)[0])]] += previous->forced_indices[t];
    }
    size_t count = 0;
    for (size_t c = 0; c < sums.size(); ++c) count += std::abs(wanted[c]);
    reuse = wanted == kept && count == previous->forced_vertices.size();
  }
  if (reuse) {
    for (size_t t = 0; t < previous->forced_vertices.size(); ++t)
      prescription.vertex_index.emplace_back(previous->forced_vertices[t],
                                             previous->forced_indices[t]);
    out.forced_vertices = previous->forced_vertices;
    out.forced_indices = previous->forced_indices;
  }
  for (size_t c = 0; c < sums.size() && !reuse; ++c) {
    if (!solver_->componentClosed()[c]) continue;
    const int missing = solver_->componentEuler()[c] - sums[c];
    for (int t = 0; t < std::abs(missing); ++t) {
      // Farthest from the elements and the forced ones already placed, in
      // the sense of the Laplacian's Green's function (one solve with the
      // connection's factor): the vertex of least potential.
      const std::vector<double> potential = solver_->sourcePotential(source_vertices);
      int best = -1;
      double low = std::numeric_limits<double>::infinity();
      for (int f = 0; f < nf; ++f) {
        if (m.faceComponent()[f] != static_cast<int>(c)) continue;
        for (int k = 0; k < 3; ++k) {
          const int v = m.face(f)[k];
          if (potential[v] < low) low = potential[v], best = v;
        }
      }
      const int sign = missing > 0 ? 1 : -1;
      prescription.vertex_index.emplace_back(best, sign);
      out.forced_vertices.push_back(best);
      out.forced_indices.push_back(sign);
      source_vertices.push_back(best);
    }
  }

  // 2. The trivial connection and its parallel face field.
  std::vector<double> u;
  const std::vector<int>& order = solver_->treeOrder();
  std::vector<double> phi(nf, 0.0);
  std::vector<Vec2> values(n, Vec2::Zero());
  auto propagatePhi = [&]() {
    for (int f : order) {
      const int e = tree_edge_[f];
      phi[f] = e < 0 ? 0.0 : phi[tree_parent_[f]] + tree_levi_civita_[f] + tree_sign_[f] * u[e];
    }
  };
  // The face field averaged at vertex v (its value in v's frame, unit).
  auto vertexValue = [&](int v) {
    Vec2 acc = Vec2::Zero();
    for (int h : m.outgoing(v)) {
      const int f = Mesh::faceOf(h);
      const Vec2& cs = corner_to_vertex_[h];
      const double c = std::cos(phi[f]), sn = std::sin(phi[f]);
      acc += m.faceArea(f) * Vec2(cs.x() * c - cs.y() * sn, cs.y() * c + cs.x() * sn);
    }
    return acc.squaredNorm() > 0 ? Vec2(acc.normalized()) : acc;
  };
  auto averageAll = [&]() {
    std::fill(values.begin(), values.end(), Vec2::Zero());
    for (int f = 0; f < nf; ++f) {
      const double a = m.faceArea(f), c = a * std::cos(phi[f]), sn = a * std::sin(phi[f]);
      for (int k = 0; k < 3; ++k) {
        const Vec2& cs = corner_to_vertex_[3 * f + k];
        values[m.face(f)[k]] += Vec2(cs.x() * c - cs.y() * sn, cs.y() * c + cs.x() * sn);
      }
    }
    for (Vec2& v : values)
      if (v.squaredNorm() > 0) v.normalize();
  };

  // 3. Phases: twist the connection so every element sees the first one's
  // offset. The twist's chains depend on the supports only, so they are
  // solved together with the connection (solveTwisted); their angles need
  // the untwisted field on the supports.
  const int rings = 1 + options_.support_rings;
  std::vector<ElementSupport> supports;
  for (const SurfaceElement& e : elements) supports.push_back(elementSupport(m, e, rings));
  separateSupports(m, elements, supports);
  std::vector<DualChain> paths;
  std::vector<size_t> phased_elements;  // the element of each path
  if (elements.size() > 1) {
    const int f0 = elements[0].at.face;
    // Elements whose supports end on the same faces (two elements in one
    // face, where the supports cannot be separated) share one phase: a second
    // chain would repeat the first (or, against element 0, vanish), which
    // makes the constraints dependent. The first of them is phased; the
    // others keep their own field on their hard ring.
    std::vector<std::vector<int>> phased{sortedFaces(supports[0].outer_faces)};
    for (size_t i = 1; i < elements.size(); ++i) {
      if (m.faceComponent()[elements[i].at.face] != m.faceComponent()[f0]) continue;
      std::vector<int> outer = sortedFaces(supports[i].outer_faces);
      if (std::find(phased.begin(), phased.end(), outer) != phased.end()) continue;
      if (supportsTouch(supports, i)) continue;
      phased.push_back(std::move(outer));
      DualChain chain;
      addMeanPath(*solver_, f0, supports[i].outer_faces, 1.0, chain);
      addMeanPath(*solver_, f0, supports[0].outer_faces, -1.0, chain);
      paths.push_back(std::move(chain));
      phased_elements.push_back(i);
    }
  }
  auto angles = [&](const std::vector<double>& untwisted) {
    u = untwisted;
    propagatePhi();
    // The phases need the field on the supports only.
    for (const ElementSupport& sup : supports)
      for (int v : sup.vertices) values[v] = vertexValue(v);
    std::vector<double> result;
    if (paths.empty()) return result;
    const double d0 = phaseOffset(supports[0], values);
    for (size_t i : phased_elements)
      result.push_back(-wrapToPi(phaseOffset(supports[i], values) - d0));
    return result;
  };
  u = solver_->solveTwisted(prescription, paths, angles);
  if (!paths.empty()) propagatePhi();
  averageAll();
  for (double a : u) out.max_adjustment = std::max(out.max_adjustment, std::abs(a));

  // One global rotation matches the first element.
  if (!elements.empty()) {
    const Mat2 rot = rotationMatrix(-phaseOffset(supports[0], values));
    for (Vec2& v : values) v = rot * v;
  }

  // 4. The elements' own fields: blended on their outer rings, exact on the hard ring.
  std::vector<Vec2> hard(n, Vec2::Zero());
  std::vector<char> is_hard(n, 0);
  for (size_t i = 0; i < elements.size(); ++i) {
    const ElementSupport& s = supports[i];
    for (size_t j = 0; j < s.vertices.size(); ++j)
      if (s.ring[j] <= 1) {
        hard[s.vertices[j]] += s.field[j];
        is_hard[s.vertices[j]] = 1;
      }
  }
  out.blend_dropped.assign(elements.size(), 0);
  for (size_t i = 0; i < elements.size(); ++i) {
    const ElementSupport& s = supports[i];
    bool ok = true;
    double widest = 0;
    for (size_t j = 0; j < s.vertices.size(); ++j) {
      if (s.ring[j] <= 1 || is_hard[s.vertices[j]]) continue;
      const Vec2& a = values[s.vertices[j]];
      const Vec2& b = s.field[j];
      if (a.squaredNorm() == 0 || b.squaredNorm() == 0) continue;
      const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
      widest = std::max(widest, angle);
      if (angle >= 0.5 * std::numbers::pi) ok = false;
    }
    out.max_blend_angle = std::max(out.max_blend_angle, widest);
    if (!ok) {
      out.blend_dropped[i] = 1;
      continue;
    }
    for (size_t j = 0; j < s.vertices.size(); ++j) {
      const int v = s.vertices[j];
      if (s.ring[j] <= 1 || is_hard[v]) continue;
      const double beta = 1.0 - static_cast<double>(s.ring[j] - 1) / s.rings;
      const Vec2 b = s.field[j];
      if (b.squaredNorm() == 0) continue;
      const Vec2 dir = ((1 - beta) * values[v] + beta * b.normalized()).normalized();
      values[v] = dir * ((1 - beta) + beta * std::min(1.0, b.norm()));
    }
  }
  for (int v = 0; v < n; ++v)
    if (is_hard[v]) values[v] = hard[v];
  out.field = VectorField(mesh_, std::move(values));
  return out;
}

}  // namespace vfd
