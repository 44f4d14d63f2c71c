#include "vfd/texsynth/surface_hierarchy.hpp"

#include <cmath>
#include <string>

#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/texsynth/tangent_walk.hpp"

namespace vfd::texsynth {

std::vector<SurfaceLevel> buildSurfaceHierarchy(const VectorField& field,
                                                const SurfaceHierarchyOptions& o) {
  if (o.levels < 1) throw InvalidInputError("--levels must be at least 1");
  if (o.points < 1) throw InvalidInputError("--points must be at least 1");
  const Mesh& domain = field.mesh();
  if (!o.scale.empty()) {
    if (o.scale.size() != static_cast<size_t>(domain.numVertices()))
      throw InvalidInputError("texture scale has " + std::to_string(o.scale.size()) +
                              " values for " + std::to_string(domain.numVertices()) + " vertices");
    for (double v : o.scale)
      if (!(v > 0) || !std::isfinite(v))
        throw InvalidInputError("texture scale " + std::to_string(v) + " is not positive");
  }
  // Subdivisions: until the finest has `points` vertices (V grows ~4x).
  // V' = V + E with E = 3F/2 on a closed mesh (a little more with a boundary).
  int subdivisions = 0;
  double v = domain.numVertices(), faces = domain.numFaces();
  while (v < o.points) {
    v += 1.5 * faces;
    faces *= 4;
    ++subdivisions;
    if (faces > (1 << 26))
      throw InvalidInputError("--points " + std::to_string(o.points) + ": too many for this mesh");
  }
  const int first = std::max(0, subdivisions - (o.levels - 1));

  std::vector<std::shared_ptr<const Mesh>> meshes;
  std::vector<std::vector<int>> parent;  // per level: face -> domain face
  MeshBuildOptions mb;
  mb.threads = o.threads;
  std::shared_ptr<const Mesh> current = field.meshPtr();
  std::vector<int> to_domain(domain.numFaces());
  for (int f = 0; f < domain.numFaces(); ++f) to_domain[f] = f;
  for (int s = 0; s <= subdivisions; ++s) {
    if (s >= first) {
      meshes.push_back(current);
      parent.push_back(to_domain);
    }
    if (s == subdivisions) break;
    SubdivisionResult r = subdivide(*current, 1, mb);
    std::vector<int> next(r.parent_face.size());
    for (size_t f = 0; f < next.size(); ++f) next[f] = to_domain[r.parent_face[f]];
    to_domain = std::move(next);
    current = std::make_shared<const Mesh>(std::move(r.mesh));
  }

  std::vector<SurfaceLevel> levels(meshes.size());
  for (size_t l = 0; l < meshes.size(); ++l) {
    const Mesh& m = *meshes[l];
    SurfaceLevel& L = levels[l];
    L.mesh = meshes[l];
    L.spacing = m.meanEdgeLength();
    L.angle.assign(m.numVertices(), 0.0);
    L.magnitude.assign(m.numVertices(), 0.0);
    L.scale.assign(m.numVertices(), 1.0);
    L.direction.assign(m.numVertices(), Vec3::Zero());
    const std::vector<int>& par = parent[l];
    parallelChunks(
        m.numVertices(), o.threads,
        [&](long long b, long long e, int) {
          for (long long vi = b; vi < e; ++vi) {
            const int vv = static_cast<int>(vi);
            const int h = m.outgoing(vv)[0];
            const int df = par[Mesh::faceOf(h)];
            // The vertex's point on the domain face (same plane: subdivision
            // does not move points).
            const Frame& fr = domain.faceFrame(df);
            const Vec2 x = fr.toLocal(m.position(vv) - domain.position(domain.face(df)[0]));
            SurfacePoint p;
            p.face = df;
            p.bary = barycentricOf(domain, df, x);
            const Vec3 w = field.evaluateWorld(p);
            L.angle[vv] = fanAngle(m, vv, w);
            L.magnitude[vv] = w.norm();
            if (L.magnitude[vv] > 0) L.direction[vv] = w / L.magnitude[vv];
            if (!o.scale.empty()) {
              const Eigen::Vector3i& t = domain.face(df);
              L.scale[vv] =
                  p.bary[0] * o.scale[t[0]] + p.bary[1] * o.scale[t[1]] + p.bary[2] * o.scale[t[2]];
            }
          }
        },
        1024);
  }
  return levels;
}

}  // namespace vfd::texsynth
