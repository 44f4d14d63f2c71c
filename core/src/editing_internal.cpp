#include "editing_internal.hpp"

#include <algorithm>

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

GammaResult gammaSearch(double delta, const std::function<FaceRegion(double)>& region_for,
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

bool regionIndicesAre(const VectorField& field, const FaceRegion& region,
                      const std::vector<std::pair<int, int>>& expected) {
  for (int f : region.faces()) {
    int want = 0;
    for (const auto& [g, idx] : expected)
      if (g == f) want = idx;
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
                       const std::vector<int>& keep, const Vec3& p, const Vec3& q,
                       double radius) {
  std::vector<char> mask(mesh.numFaces(), 1);
  if (radius > 0) {
    Region disk;
    disk.kind = Region::Kind::Disk;
    disk.center = 0.5 * (p + q);
    disk.radius = radius;
    mask = regionFromSpec(mesh, disk).mask();
  }
  for (const auto& s : sings) mask[s.point.face] = 0;
  for (int f : keep) mask[f] = 1;
  return FaceRegion::fromMask(std::move(mask));
}

FaceRegion blockRegion(const Mesh& mesh, const FlowRegionGrower& grower, const FaceRegion& omega,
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
  std::vector<char> mask = omega.intersection(back).mask();
  for (int f : extra.faces()) mask[f] = 1;
  FaceRegion r = connectedComponent(mesh, FaceRegion::fromMask(std::move(mask)), seed);
  return fill ? fillHoles(mesh, r, keep_out) : r;
}

FaceRegion capsuleFaces(const Mesh& mesh, const Vec3& p, const Vec3& q, double radius) {
  std::vector<char> mask(mesh.numFaces(), 0);
  if (radius > 0 && mesh.isPlanar()) {
    // One pass: a face's centroid tested against the three disks.
    const Vec3 centers[3] = {p, Vec3(0.5 * (p + q)), q};
    const double r2 = radius * radius;
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const auto& t = mesh.face(f);
      const Vec3 c = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
      for (const Vec3& o : centers) {
        const double dx = c.x() - o.x(), dy = c.y() - o.y();
        if (dx * dx + dy * dy <= r2) {
          mask[f] = 1;
          break;
        }
      }
    }
  } else if (radius > 0) {
    for (const Vec3& c : {p, Vec3(0.5 * (p + q)), q}) {
      Region disk;
      disk.kind = Region::Kind::Disk;
      disk.center = c;
      disk.radius = radius;
      const FaceRegion d = regionFromSpec(mesh, disk);
      for (int f : d.faces()) mask[f] = 1;
    }
  }
  return FaceRegion::fromMask(std::move(mask));
}

EditOutcome failure(const VectorField& field, std::string message) {
  EditOutcome o;
  o.ok = false;
  o.message = std::move(message);
  o.field = field;
  return o;
}

}  // namespace vfd::detail
