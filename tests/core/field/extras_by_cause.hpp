#pragma once
// Test and measurement helper (issue #14 item 2, not part of the library):
// attributes each extra singularity of a paper-method field to a cause.
//
// For an extra singularity on face f, the dominant element is the one whose
// basis field is largest over f's vertices. Its cause is, in this order:
//   far field   a vertex of f where the design field is exactly zero (the
//               weights underflowed: the analysis then reads the vertex
//               frame's e1, an arbitrary direction);
//   cut locus   over an edge of f or of a face sharing a vertex with f, the
//               dominant element's shortest-path transport jumps by more
//               than pi/2 against the mesh's connection (the cut locus of
//               the geodesic polar map, where the distance has its critical
//               points and the transported vectors of two sides meet);
//   disk        f has vertices on both sides of the dominant element's
//               projection disk (TwoRegion), where the projected angle meets
//               the traced one;
//   other       none of these (the superposition of several elements).
// `regular` counts, beside the causes, the extras whose dominant element is
// regular. The cut locus is always read from the shortest-path maps (the
// issue's cause), also for fields built with the vector heat transport.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd::test {

struct ExtrasByCause {
  int extra = 0;
  int far_field = 0;
  int cut_locus = 0;
  int disk = 0;
  int other = 0;
  int regular = 0;
};

/// Rotation carrying a vector of tail(h)'s vertex frame to head(h)'s along
/// the edge (the normalized-angle connection of the analysis); h interior.
inline double vertexConnection(const Mesh& m, int h) {
  return m.halfedgeAngle(m.twin(h)) + kPi - m.halfedgeAngle(h);
}

/// Per face: 1 when the transport jumps by more than pi/2 against the
/// connection over one of its interior edges.
inline std::vector<char> transportJumpFaces(const Mesh& m, const std::vector<double>& transport) {
  std::vector<char> out(m.numFaces(), 0);
  for (int h = 0; h < m.numHalfedges(); ++h) {
    if (m.twin(h) < 0) continue;
    const double d = wrapToPi(transport[m.head(h)] - transport[m.tail(h)] - vertexConnection(m, h));
    if (std::abs(d) > kPi / 2) out[Mesh::faceOf(h)] = 1;
  }
  return out;
}

/// `extra` per singularity: true for the extras (SingularityRoles::element <
/// 0). Throws as PolarMapper / surfaceBasisField.
inline ExtrasByCause extrasByCause(const VectorField& field,
                                   const std::vector<Singularity>& singularities,
                                   const std::vector<bool>& extra,
                                   const std::vector<SurfaceElement>& elements) {
  const std::shared_ptr<const Mesh>& mesh = field.meshPtr();
  const Mesh& m = *mesh;
  PolarMapOptions o;
  o.method = PolarMapMethod::TwoRegion;
  const PolarMapper mapper(mesh, o);
  std::vector<PolarMap> maps;
  std::vector<std::vector<Vec2>> basis;
  std::vector<double> disk_radius;
  for (const SurfaceElement& e : elements) {
    maps.push_back(mapper.compute(e.at));
    basis.push_back(surfaceBasisField(maps.back(), e));
    std::vector<double> r = maps.back().radius;
    const int k = std::clamp(maps.back().disk_vertices, 1, static_cast<int>(r.size()));
    std::nth_element(r.begin(), r.begin() + (k - 1), r.end());
    disk_radius.push_back(r[k - 1]);
  }
  std::vector<std::vector<char>> jumps(elements.size());
  ExtrasByCause out;
  for (size_t s = 0; s < singularities.size(); ++s) {
    if (!extra[s]) continue;
    ++out.extra;
    const int f = singularities[s].point.face;
    const auto& tri = m.face(f);
    int dom = 0;
    double best = -1;
    for (size_t e = 0; e < elements.size(); ++e) {
      double w = 0;
      for (int c = 0; c < 3; ++c) w += basis[e][tri[c]].norm();
      if (w > best) best = w, dom = static_cast<int>(e);
    }
    if (elements.empty()) {
      ++out.other;
      continue;
    }
    out.regular += elements[dom].regular;
    bool zero = false;
    for (int c = 0; c < 3; ++c) zero = zero || field.value(tri[c]).squaredNorm() == 0.0;
    if (zero) {
      ++out.far_field;
      continue;
    }
    if (jumps[dom].empty()) jumps[dom] = transportJumpFaces(m, maps[dom].transport);
    bool jump = false;
    for (int c = 0; c < 3; ++c)
      for (int h0 : m.outgoing(tri[c])) jump = jump || jumps[dom][Mesh::faceOf(h0)];
    if (jump) {
      ++out.cut_locus;
      continue;
    }
    int inside = 0;
    for (int c = 0; c < 3; ++c) inside += maps[dom].radius[tri[c]] <= disk_radius[dom];
    if (inside > 0 && inside < 3) {
      ++out.disk;
      continue;
    }
    ++out.other;
  }
  return out;
}

}  // namespace vfd::test
