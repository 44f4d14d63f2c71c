#include "vfd/core/movement.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "editing_internal.hpp"
#include "vfd/core/errors.hpp"
#include "vfd/core/matrix_actions.hpp"
#include "vfd/core/region_growing.hpp"

namespace vfd {

namespace {

std::string point(const Vec3& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g)", p.x(), p.y());
  return buf;
}

Vec2 faceLocal(const Mesh& m, int f, const Vec3& p) {
  return m.faceFrame(f).toLocal(p - m.position(m.face(f)[0]));
}

struct Attempt {
  EditOutcome outcome;
  std::string reason;
};

// Movement in the field transformed by A (the singularity is a source there).
Attempt moveTransformed(const VectorField& V, const std::vector<Singularity>& sings, int which,
                        int T, const Vec3& target, const Mat2& A, const MoveOptions& o) {
  Attempt out;
  const Mesh& m = V.mesh();
  const VectorField W = applyMatrix(V, A);
  const std::vector<Singularity> ws = detail::singularitiesAt(W, sings, o.singularities);
  const Singularity& s = ws[which];
  const int f_old = s.point.face;
  const double span = std::max((s.position - target).norm(), m.meanEdgeLength());
  const FaceRegion allowed = detail::growthFaces(
      m, ws, {f_old}, s.position, target,
      o.max_region_radius > 0 ? std::max(o.max_region_radius * span, 8 * m.meanEdgeLength()) : 0);
  // M, a neighbourhood of the singularity (§5.3.2): two rings of faces, so
  // that a singularity on an edge or a vertex reaches every side.
  const FaceRegion source_ring = [&] {
    const FaceRegion ring = dilate(m, FaceRegion(m.numFaces(), {f_old}), 2);
    std::vector<int> keep;
    for (int f : ring.faces())
      if (f == f_old || allowed.contains(f)) keep.push_back(f);
    return FaceRegion(m.numFaces(), keep);
  }();
  const FlowRegionGrower grower(W, allowed);
  const FaceRegion omega = grower.grow(source_ring.faces(), FlowDirection::Forward, allowed);
  if (!omega.contains(T)) {
    out.reason = "the target is not downstream of the singularity (no connecting orbit)";
    return out;
  }
  // s': a few edges down the flow from the target.
  TraceOptions lead = o.trace;
  lead.max_length = o.lead_distance * m.meanEdgeLength();
  const StreamlineTracer tracer(W, ws, lead);
  const Trajectory down = tracer.trace(T, faceLocal(m, T, target), true);
  if (down.points.empty() || down.length < 0.5 * m.meanEdgeLength()) {
    out.reason = "the flow does not leave the target's triangle";
    return out;
  }
  const Vec3 sp = down.points.back();
  const int fsp = down.faces.back();
  // J: the trajectory of s' across the flow, both ways.
  const VectorField Wt = applyMatrix(W, rotationMatrix(std::numbers::pi / 2));
  const std::vector<Singularity> wts = detail::singularitiesAt(Wt, sings, o.singularities);
  TraceOptions across = o.trace;
  across.max_length =
      o.max_transverse_length > 0
          ? o.max_transverse_length
          : std::min(0.25 * m.bboxDiagonal(),
                     2.0 * std::max((s.position - target).norm(), m.meanEdgeLength()));
  const StreamlineTracer tracer_t(Wt, wts, across);
  const Trajectory j1 = tracer_t.trace(fsp, faceLocal(m, fsp, sp), true);
  const Trajectory j2 = tracer_t.trace(fsp, faceLocal(m, fsp, sp), false);
  const PoincareIndexResult idx = [&] {
    PoincareIndexResult r;
    for (const auto& x : ws) r.singular_faces.push_back(x.point.face);
    std::sort(r.singular_faces.begin(), r.singular_faces.end());
    return r;
  }();
  const FaceRegion target_ring = dilate(m, FaceRegion(m.numFaces(), {T}));
  const double dist = std::max((s.position - target).norm(), m.meanEdgeLength());
  FaceRegion around;
  auto region_for = [&](double gamma) {
    return detail::blockRegion(m, grower, omega, allowed, j1, j2, fsp, gamma, around, f_old,
                               idx.singular_faces, o.fill_holes);
  };
  const auto& tv = m.face(T);
  auto check = [&](const FaceRegion& r) {
    ConleyCheck c = checkConleyConditions(W, idx, r, {f_old}, BlockKind::Source);
    if (c.ok && !r.contains(T)) {
      c.ok = false;
      c.reason = "the region does not reach the target";
    }
    return c;
  };
  // Linear field in T with its zero at the target.
  const Vec2 xt = faceLocal(m, T, target);
  auto forced = [&](const Mat2& J) {
    std::array<Vec2, 3> w;
    for (int c = 0; c < 3; ++c) w[c] = J * (m.cornerLocal(T, c) - xt);
    return w;
  };
  // One copy of W whose three values at T are set per candidate (the
  // fluxes across T's edges only read those).
  VectorField probe = W;
  auto leavesT = [&](const std::array<Vec2, 3>& w) {
    for (int c = 0; c < 3; ++c) probe.setValue(tv[c], w[c]);
    for (int c = 0; c < 3; ++c) {
      const Vec2 fl = halfedgeFlux(probe, 3 * T + c);
      if (!(fl.x() > 0 && fl.y() > 0)) return false;
    }
    return true;
  };
  // The singularity's own Jacobian (transformed), blended towards an
  // isotropic source until the flow leaves T on every edge and the Jacobian,
  // transformed back, keeps the singularity's type.
  const Mat2 Ainv = A.inverse();
  const Mat2 Jw = s.jacobian / std::max(s.jacobian.norm(), 1e-300);
  std::array<Vec2, 3> force = forced(Mat2::Identity());
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Mat2 J = (1 - t) * Jw + t * Mat2::Identity() / std::sqrt(2.0);
    const std::array<Vec2, 3> w = forced(J);
    if (!leavesT(w)) continue;
    force = w;
    if (classifyJacobian(Ainv * J, o.singularities) == sings[which].type) break;
  }
  double have = 0, want = 0;
  for (int c = 0; c < 3; ++c) {
    have += force[c].norm();
    want += W.value(tv[c]).norm();
  }
  if (want == 0) want = have;
  for (auto& w : force) w *= want / have;
  auto attempt = [&](const FaceRegion& r) -> std::optional<VectorField> {
    for (int c = 0; c < 3; ++c)
      if (m.isBoundaryVertex(tv[c])) return std::nullopt;
    const FaceRegion L = r.minus(FaceRegion(m.numFaces(), {T}));
    VectorField w = W;
    for (int c = 0; c < 3; ++c) w.setValue(tv[c], force[c]);
    const RegionSmoother smoother(V.meshPtr(), L);
    VectorField sm = smoother.smooth(w);
    if (detail::regionIndicesAre(sm, r, {{T, 1}})) return sm;
    // The vector Laplacian left a pair: extend the boundary angles about the
    // forced source instead (same factorisation).
    std::optional<VectorField> p = smoother.smoothPolar(w, target);
    if (p && detail::regionIndicesAre(*p, r, {{T, 1}})) return p;
    return std::nullopt;
  };
  detail::GammaResult g;
  for (double c : o.capsule_radii) {
    around = detail::capsuleFaces(m, s.position, target,
                                  c > 0 ? std::max(c * dist, m.meanEdgeLength()) : 0.0);
    around.insert(f_old);
    for (int f : target_ring.faces()) around.insert(f);
    // M belongs to R: without it a wedge-shaped R has the singularity's face
    // on its boundary, whose vertices smoothing must keep.
    for (int f : source_ring.faces()) around.insert(f);
    g = detail::gammaSearch(o.delta, region_for, check, attempt);
    if (g.ok) break;
    if (out.reason.empty()) out.reason = g.last_reason;
  }
  if (!g.ok) return out;
  std::vector<int> changed = interiorVertices(m, g.region.minus(FaceRegion(m.numFaces(), {T})));
  for (int c = 0; c < 3; ++c) changed.push_back(tv[c]);
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  VectorField result = detail::writeBack(V, g.field, changed, Ainv);
  if (!detail::regionIndicesAre(result, g.region, {{T, sings[which].index}})) {
    out.reason = "transforming back left a singularity in the region";
    return out;
  }
  const Singularity moved =
      makeSingularity(result, T, faceZero(result, T), sings[which].index, o.singularities);
  if (moved.type != sings[which].type) {
    out.reason = std::string("the moved singularity would become a ") + toString(moved.type);
    return out;
  }
  EditOutcome& e = out.outcome;
  e.ok = true;
  e.field = std::move(result);
  e.region = std::move(g.region);
  e.changed_vertices = std::move(changed);
  e.gamma = g.gamma;
  return out;
}

}  // namespace

EditOutcome moveSingularity(const VectorField& field, const std::vector<Singularity>& singularities,
                            int which, const Vec3& target, const MoveOptions& options) {
  if (which < 0 || which >= static_cast<int>(singularities.size()))
    throw InvalidInputError("move: singularity " + std::to_string(which) + " is not in [0, " +
                            std::to_string(singularities.size()) + ")");
  const Mesh& m = field.mesh();
  const Singularity& s = singularities[which];
  const std::string name = std::string(toString(s.type)) + " at " + point(s.position);
  if (!m.isPlanar())
    return detail::failure(field, "move: moving a singularity needs a plane/image domain");
  if (std::abs(s.index) != 1)
    return detail::failure(field, "move: the " + name + " has Poincaré index " +
                                      std::to_string(s.index) + ", not +1 or -1");
  const int T = locatePlanarFace(m, target);
  if (T < 0)
    return detail::failure(field, "move: the target " + point(target) + " is outside the domain");
  for (int c = 0; c < 3; ++c)
    if (m.isBoundaryVertex(m.face(T)[c]))
      return detail::failure(field, "move: the target " + point(target) +
                                        " is in a triangle on the domain boundary");
  // A source forced at a point near T's boundary leaves T only if it is
  // almost isotropic, and on an edge or a vertex (round numbers on a grid
  // often are) its index goes to a neighbour: keep the target at least
  // options.target_margin (barycentric) inside T.
  const Vec3 inside = [&] {
    const auto& tv = m.face(T);
    const Vec3 b = barycentricOf(m, T, faceLocal(m, T, target));
    const double bmin = b.minCoeff(), margin = std::clamp(options.target_margin, 0.0, 0.3);
    if (bmin >= margin) return target;
    const double lambda = (margin - bmin) / (1.0 / 3.0 - bmin);
    const Vec3 c = (1 - lambda) * b + Vec3::Constant(lambda / 3.0);
    return Vec3(c[0] * m.position(tv[0]) + c[1] * m.position(tv[1]) + c[2] * m.position(tv[2]));
  }();
  Mat2 F = Mat2::Identity();
  if (s.index < 0) F = mirrorMatrix(0.0);  // Fig. 12: the saddle becomes index +1
  // The tiny extra turn breaks ties of an exactly radial field (an element
  // placed on a vertex), along whose edges the flux would be exactly zero so
  // that region growing and the Conley index see tangencies everywhere.
  const double theta0 = sourceRotationAngle(F * s.jacobian) + 1e-10;
  std::vector<double> angles{theta0};
  for (int k = 1; k <= options.extra_rotations; ++k) {
    angles.push_back(theta0 + k * std::numbers::pi / 8);
    angles.push_back(theta0 - k * std::numbers::pi / 8);
  }
  std::string reason;
  for (double theta : angles) {
    Attempt a = moveTransformed(field, singularities, which, T, inside,
                                rotationMatrix(theta) * F, options);
    if (a.outcome.ok) {
      a.outcome.rotation = theta;
      a.outcome.reflected = s.index < 0;
      return std::move(a.outcome);
    }
    if (reason.empty()) reason = a.reason;
  }
  return detail::failure(field, "move: cannot move the " + name + " to " + point(target) + ": " +
                                    reason);
}

}  // namespace vfd
