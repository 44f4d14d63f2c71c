#include "editing/topological_editing.hpp"

#include <algorithm>
#include <cmath>

namespace vfd::detail {

std::vector<Singularity> singularitiesAt(const VectorField& field,
                                         const std::vector<Singularity>& at,
                                         const SingularityOptions& options) {
  std::vector<Singularity> out;
  out.reserve(at.size());
  const Mesh& m = field.mesh();
  for (const Singularity& s : at) {
    Singularity t = makeSingularity(field, s.point.face, s.point.local(m), s.index, options);
    t.id = s.id;
    t.point = s.point;
    t.position = s.position;
    out.push_back(t);
  }
  return out;
}

std::vector<int> facesAlong(const std::vector<Vec3>& points, const std::vector<int>& faces,
                            double length) {
  std::vector<int> out;
  double s = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i > 0) s += (points[i] - points[i - 1]).norm();
    if (s > length && i > 0) break;
    out.push_back(faces[i]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Trajectory traceFromSaddle(const StreamlineTracer& tracer, const VectorField& field,
                           const Singularity& saddle, int saddle_index, const Vec3& dir,
                           double sign, bool forward) {
  const Mesh& m = field.mesh();
  const double offset = 1e-2 * m.meanEdgeLength();
  Trajectory out;
  out.points.push_back(saddle.position);
  out.faces.push_back(saddle.point.face);
  int f = saddle.point.face;
  Vec2 x = saddle.point.local(m);
  if (!tracer.moveStraight(f, x, sign * offset * m.faceFrame(f).toLocal(dir))) {
    out.end = Separatrix::End::Boundary;
    return out;
  }
  Trajectory t = tracer.trace(f, x, forward, saddle_index);
  out.points.insert(out.points.end(), t.points.begin(), t.points.end());
  out.faces.insert(out.faces.end(), t.faces.begin(), t.faces.end());
  out.end = t.end;
  out.end_singularity = t.end_singularity;
  out.length = t.length + offset;
  return out;
}

GammaResult gammaSearch(
    double delta, const std::function<FaceRegion(double)>& region_for,
    const std::function<ConleyCheck(const FaceRegion&)>& check,
    const std::function<std::optional<VectorField>(const FaceRegion&)>& attempt) {
  GammaResult best;
  double gamma = 1.0, dgamma = 0.5;
  // Face sets already decided (a later gamma often gives the same faces as
  // an earlier one, not only the previous one) and their decisions.
  std::vector<std::pair<FaceRegion, bool>> decided;
  while (gamma > 0.0 && dgamma > delta) {
    const FaceRegion region = region_for(gamma);
    bool ok = false;
    const auto seen = std::find_if(decided.begin(), decided.end(),
                                   [&](const auto& d) { return d.first == region; });
    if (seen != decided.end()) {
      ok = seen->second;  // same faces as an earlier gamma: same decision
    } else {
      const ConleyCheck c = check(region);
      ok = c.ok;
      if (!ok) {
        best.last_reason = c.reason;
      } else if (std::optional<VectorField> smoothed = attempt(region)) {
        if (!best.ok || region.size() > best.region.size()) {
          best.ok = true;
          best.gamma = gamma;
          best.region = region;
          best.field = std::move(*smoothed);
        }
      } else {
        ok = false;
        best.last_reason = "smoothing the region left a singularity in it";
      }
      decided.emplace_back(region, ok);
    }
    if (ok && gamma >= 1.0) break;  // the whole length works: nothing larger to try
    gamma += ok ? dgamma : -dgamma;
    dgamma /= 2;
  }
  return best;
}

namespace {
// True when faceIndex(field, f) is certainly 0, decided without its atan2s. On
// a planar mesh faceIndex sums, over the face's edges, the angle atan2(cross,
// dot) between the corner values (frames coincide, no corner turn), with
// exactly the dot products below. When all three are positive, each angle is
// within (-pi/2, pi/2) and the three values lie in an open half-plane, so
// the angles sum to 0 up to a few ulps and round to index 0. Exactly-zero
// values (faceIndex perturbs them) are left to faceIndex.
bool indexCertainlyZero(const VectorField& field, int f) {
  const Mesh& m = field.mesh();
  if (!m.isPlanar()) return false;
  Vec2 w[3];
  for (int c = 0; c < 3; ++c) {
    const Vec2& x = field.value(m.face(f)[c]);
    if (x.x() == 0.0 && x.y() == 0.0) return false;
    w[c] = field.transported(f, c, 0.0);
  }
  return w[0].dot(w[1]) > 0.0 && w[1].dot(w[2]) > 0.0 && w[2].dot(w[0]) > 0.0;
}
}  // namespace

bool regionIndicesAre(const VectorField& field, const FaceRegion& region,
                      const std::vector<std::pair<int, int>>& expected) {
  for (int f : region.faces()) {
    int want = 0;
    for (const auto& [g, idx] : expected)
      if (g == f) want = idx;
    if (want == 0 && indexCertainlyZero(field, f)) continue;
    if (faceIndex(field, f) != want) return false;
  }
  return true;
}

VectorField writeBack(const VectorField& original, const VectorField& working,
                      const std::vector<int>& vertices, const Mat2& Ainv) {
  VectorField out = original;
  for (int v : vertices) out.setValue(v, Ainv * working.value(v));
  return out;
}

FaceRegion growthFaces(const Mesh& mesh, const std::vector<Singularity>& sings,
                       const std::vector<int>& keep, const Vec3& p, const Vec3& q, double radius) {
  RegionSpec spec;  // the whole mesh, or the disk about the midpoint
  if (radius > 0) {
    spec.kind = RegionSpec::Kind::Disk;
    spec.center = 0.5 * (p + q);
    spec.radius = radius;
  }
  FaceRegion r = regionFromSpec(mesh, spec);
  for (const auto& s : sings) r.erase(s.point.face);
  for (int f : keep) r.insert(f);
  return r;
}

Block blockWithStructure(const Mesh& mesh, const FlowRegionGrower& grower, const FaceRegion& omega,
                         const FaceRegion& allowed, const Trajectory& a, const Trajectory& b,
                         int n_face, double gamma, const FaceRegion& extra, int seed,
                         const std::vector<int>& keep_out, bool fill) {
  std::vector<int> n = facesAlong(a.points, a.faces, gamma * a.length);
  const std::vector<int> n2 = facesAlong(b.points, b.faces, gamma * b.length);
  n.insert(n.end(), n2.begin(), n2.end());
  n.push_back(n_face);
  std::vector<int> seeds;
  for (int f : n)
    if (allowed.contains(f)) seeds.push_back(f);
  const FaceRegion back = grower.grow(seeds, FlowDirection::Backward, allowed);
  Block out;
  out.region = connectedComponent(mesh, omega.intersection(back).united(extra), seed);
  // One component by construction: no second search for components.
  out.structure = regionStructure(
      mesh, out.region, ComponentLabels{std::vector<int>(out.region.faces().size(), 0), 1});
  if (!fill) return out;
  FaceRegion filled = fillHoles(mesh, out.region, out.structure, keep_out);
  if (filled == out.region) return out;
  out.region = std::move(filled);
  out.structure = regionStructure(mesh, out.region);
  return out;
}

FaceRegion capsuleFaces(const Mesh& mesh, const Vec3& p, const Vec3& q, double radius) {
  const int nf = mesh.numFaces();
  if (!(radius > 0)) return FaceRegion(nf);
  const Vec3 centers[3] = {p, Vec3(0.5 * (p + q)), q};
  if (!mesh.isPlanar()) {
    FaceRegion r(nf);
    for (const Vec3& c : centers) {
      RegionSpec disk;
      disk.kind = RegionSpec::Kind::Disk;
      disk.center = c;
      disk.radius = radius;
      r = r.united(regionFromSpec(mesh, disk));
    }
    return r;
  }
  return planarDiskFaces(mesh, {centers[0], centers[1], centers[2]}, radius);
}

FaceRegion tubeFaces(const Mesh& mesh, const Trajectory& path, double radius) {
  const int nf = mesh.numFaces();
  if (!(radius > 0) || path.points.empty()) return FaceRegion(nf);
  std::vector<Vec3> samples;
  for (size_t i = 0; i < path.points.size(); ++i) {
    if (i > 0) {
      const Vec3& a = path.points[i - 1];
      const Vec3& b = path.points[i];
      const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.5 * radius)));
      for (int k = 1; k < steps; ++k) samples.push_back(a + (b - a) * (double(k) / steps));
    }
    samples.push_back(path.points[i]);
  }
  const double r2 = radius * radius;
  auto near = [&](int f) {
    const auto& t = mesh.face(f);
    const Vec3 c = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
    return std::any_of(samples.begin(), samples.end(),
                       [&](const Vec3& q) { return (c - q).squaredNorm() <= r2; });
  };
  std::vector<char> seen(nf, 0);
  std::vector<int> faces, stack;
  for (int f : path.faces)
    if (f >= 0 && f < nf && !seen[f]) {
      seen[f] = 1;
      faces.push_back(f);
      stack.push_back(f);
    }
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int c = 0; c < 3; ++c) {
      const int g = mesh.adjacentFace(3 * f + c);
      if (g < 0 || seen[g]) continue;
      seen[g] = 1;
      if (!near(g)) continue;
      faces.push_back(g);
      stack.push_back(g);
    }
  }
  return FaceRegion(nf, faces);
}

TopologicalEditResult failure(const VectorField& field, std::string message) {
  TopologicalEditResult o;
  o.ok = false;
  o.message = std::move(message);
  o.field = field;
  return o;
}

}  // namespace vfd::detail
