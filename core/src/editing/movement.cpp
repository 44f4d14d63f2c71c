#include "vfd/core/editing/movement.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "editing/topological_editing.hpp"
#include "vfd/core/editing/matrix_actions.hpp"
#include "vfd/core/editing/polar_extension.hpp"
#include "vfd/core/editing/region_growing.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/vector_heat.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

std::string point(const Mesh& m, const Vec3& p) {
  char buf[96];
  if (m.isPlanar())
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g)", p.x(), p.y());
  else
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
  return buf;
}

Vec2 faceLocal(const Mesh& m, int f, const Vec3& p) {
  return m.faceFrame(f).toLocal(p - m.position(m.face(f)[0]));
}

// The working transform of one attempt, under which the singularity is a
// source: vertex v's value is multiplied by A_v = global * mirror_v.
// Without mirrors A_v = global everywhere, a scaled rotation on a curved mesh
// (frame independent, §6.3) or any matrix on the plane (where it is also the
// global mirror of a saddle, Fig. 12). With mirrors (a saddle on a curved
// mesh), mirror_v reflects across an axis parallel-transported from the
// centre of a disk D (see moveSingularity) and is the identity off D.
struct Working {
  Mat2 global = Mat2::Identity();
  const std::vector<Mat2>* mirrors = nullptr;
  Mat2 at(int v) const { return mirrors ? Mat2(global * (*mirrors)[v]) : global; }
  VectorField apply(const VectorField& field) const {
    if (!mirrors) return applyMatrix(field, global);
    VectorField out = field;
    for (int v = 0; v < field.size(); ++v) out.setValue(v, at(v) * field.value(v));
    return out;
  }
  // out = original with out[v] = A_v^-1 working[v] for the listed vertices.
  VectorField undo(const VectorField& original, const VectorField& working,
                   const std::vector<int>& vertices) const {
    if (!mirrors) return detail::writeBack(original, working, vertices, global.inverse());
    VectorField out = original;
    for (int v : vertices) out.setValue(v, at(v).inverse() * working.value(v));
    return out;
  }
  // A^-1 in the face frame of f (the frame the Jacobians there live in): the
  // matrix of f's corner 0 carried into f's frame.
  Mat2 inverseInFace(const Mesh& m, int f) const {
    if (!mirrors) return global.inverse();
    const Mat2 t = rotationMatrix(m.cornerTransportCos(f, 0), m.cornerTransportSin(f, 0));
    return t * at(m.face(f)[0]).inverse() * t.transpose();
  }
};

// Goals of the same-type path (see movement.hpp): the eigenvalue ratio of a
// node (smaller over larger magnitude) and |Im| / |Re| of a focus. Close to
// isotropic, because the target is often near an edge of T (at least
// target_margin inside), where the flow of a node whose eigenvalues differ
// by 30 % already turns back into T along part of that edge; still far from
// the node/focus boundary for rounding: a node at 0.95 has (l1 - l2)^2 =
// 2.5e-3 l1^2, a focus at 0.02 has |Im| / |lambda| = 0.02, both far above
// SingularityOptions::node_tolerance (1e-9).
constexpr double kNodeRatio = 0.95;
constexpr double kFocusRatio = 0.02;

// P = D + E with D the dominant one of P's conformal part [[a, -b], [b, a]]
// and anticonformal part [[c, d], [d, -c]]: det(D + s E) = |D|^2 - s^2 |E|^2
// (or its negative) keeps det P's sign for s in [0, 1], and D has orthogonal
// columns of equal length.
std::pair<Mat2, Mat2> splitConformal(const Mat2& P) {
  const double a = 0.5 * (P(0, 0) + P(1, 1)), b = 0.5 * (P(1, 0) - P(0, 1));
  Mat2 C;
  C << a, -b, b, a;
  const Mat2 E = P - C;
  if (C.norm() >= E.norm()) return {C, E};
  return {E, C};
}

double logBlend(double from, double to, double t) {
  return std::exp((1 - t) * std::log(from) + t * std::log(to));
}

// Jacobians of the same linear type as J (a source, sink or focus; any other
// type returns nothing) for t = 0, 0.25, ..., 1: J = P(t) M(t) P(t)^-1 with
// P(t) = D + (1 - t) E (splitConformal of J's real eigenbasis, so t = 1 has
// an orthogonal one) and M(t) J's real normal form with its ratio moved
// towards kNodeRatio or kFocusRatio in log space. t = 0 is J itself.
std::vector<Mat2> sameTypePath(const Mat2& J, SingularityType type) {
  std::vector<Mat2> out;
  const bool node = type == SingularityType::Source || type == SingularityType::Sink;
  const bool focus =
      type == SingularityType::RepellingFocus || type == SingularityType::AttractingFocus;
  if (!node && !focus) return out;
  const auto ev = eigenvalues2(J);
  Mat2 P = Mat2::Identity();
  Mat2 M0 = Mat2::Zero();
  double ratio = 1.0, goal = 1.0;
  if (node) {
    // Larger magnitude first.
    double big = ev[0].real(), small = ev[1].real();
    if (std::abs(small) > std::abs(big)) std::swap(big, small);
    if (big == 0.0 || small == 0.0 || (big > 0) != (small > 0)) return out;
    ratio = small / big;
    goal = kNodeRatio;
    // A (nearly) star node has no reliable eigenbasis: e1, e2 serve.
    if (ratio < 1.0 - 1e-6) {
      P.col(0) = eigenvector2(J, big);
      P.col(1) = eigenvector2(J, small);
      if (std::abs(P.determinant()) < 1e-12) P = Mat2::Identity();
    }
    M0 << big, 0.0, 0.0, big;
  } else {
    const double a = ev[0].real(), b = std::abs(ev[0].imag());
    if (a == 0.0 || b == 0.0) return out;
    // Complex eigenvector w = u + i v of lambda = a + i b: J u = a u - b v,
    // J v = b u + a v, so J [u v] = [u v] [[a, b], [-b, a]].
    const std::complex<double> lambda(a, b);
    std::complex<double> w0, w1;
    if (std::abs(J(0, 1)) >= std::abs(J(1, 0))) {
      w0 = J(0, 1);
      w1 = lambda - J(0, 0);
    } else {
      w0 = lambda - J(1, 1);
      w1 = J(1, 0);
    }
    P << w0.real(), w0.imag(), w1.real(), w1.imag();
    if (std::abs(P.determinant()) < 1e-300) return out;
    ratio = b / std::abs(a);
    goal = kFocusRatio;
    M0 << a, 0.0, 0.0, a;
  }
  const auto [D, E] = splitConformal(P);
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    if (t == 0.0) {
      out.push_back(J);
      continue;
    }
    const Mat2 Pt = D + (1 - t) * E;
    const double r = logBlend(ratio, goal, t);
    Mat2 Mt = M0;
    if (node) {
      Mt(1, 1) = M0(0, 0) * r;
    } else {
      Mt(0, 1) = std::abs(M0(0, 0)) * r;
      Mt(1, 0) = -Mt(0, 1);
    }
    out.push_back(Pt * Mt * Pt.inverse());
  }
  return out;
}

// A move may deliver `arrived` for `original`: the same type, or with
// keep_type off the other type of a repeller's or an attractor's Conley
// class (a center keeps its exact type: no other type shares its block).
bool deliverable(SingularityType arrived, SingularityType original, bool keep_type) {
  if (arrived == original) return true;
  if (keep_type) return false;
  const ConleyClass c = conleyClass(original);
  return (c == ConleyClass::Repeller || c == ConleyClass::Attractor) && conleyClass(arrived) == c;
}

struct MoveAttempt {
  TopologicalEditResult outcome;
  std::string reason;
};

bool within(const FaceRegion& r, const FaceRegion& outer) {
  for (int f : r.faces())
    if (!outer.contains(f)) return false;
  return true;
}

// Face sets that depend only on the singularity's position and the target,
// not on the transform: built once for all the rotations tried (on a curved
// mesh every disk is a shortest-path search).
struct Shared {
  /// The faces region growing may enter.
  FaceRegion allowed;
  /// The capsule per MoveOptions::capsule_radii, built on first use.
  std::vector<std::optional<FaceRegion>> capsules;
};

Shared sharedRegions(const Mesh& m, const std::vector<Singularity>& sings, int which,
                     const Vec3& target, const FaceRegion& valid, const MoveOptions& o) {
  Shared sh;
  const Singularity& s = sings[which];
  const double span = std::max((s.position - target).norm(), m.meanEdgeLength());
  sh.allowed = detail::growthFaces(
      m, sings, {s.point.face}, s.position, target,
      o.max_region_radius > 0 ? std::max(o.max_region_radius * span, 8 * m.meanEdgeLength()) : 0);
  if (!valid.empty()) sh.allowed = sh.allowed.intersection(valid);
  sh.capsules.resize(o.capsule_radii.size());
  return sh;
}

// Movement in the field transformed by A (the singularity is a source there).
// `valid` (empty: every face) holds the faces on which the transformed field
// is meaningful; every region the movement uses stays inside it.
MoveAttempt moveTransformed(const VectorField& V, const std::vector<Singularity>& sings, int which,
                            int T, const Vec3& target, const Working& A, const FaceRegion& valid,
                            Shared& shared, const MoveOptions& o) {
  MoveAttempt out;
  const Mesh& m = V.mesh();
  const VectorField W = A.apply(V);
  const std::vector<Singularity> ws = detail::singularitiesAt(W, sings, o.singularities);
  const Singularity& s = ws[which];
  const int f_old = s.point.face;
  const FaceRegion& allowed = shared.allowed;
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
  detail::Block last;  // the latest candidate: the check reuses its structure
  auto region_for = [&](double gamma) {
    last = detail::blockWithStructure(m, grower, omega, allowed, j1, j2, fsp, gamma, around, f_old,
                                      idx.singular_faces, o.fill_holes);
    return last.region;
  };
  const auto& tv = m.face(T);
  auto check = [&](const FaceRegion& r) {
    ConleyCheck c = r == last.region ? checkConleyConditions(W, idx, r, last.structure, {f_old},
                                                             BlockKind::Source)
                                     : checkConleyConditions(W, idx, r, {f_old}, BlockKind::Source);
    if (c.ok && !r.contains(T)) {
      c.ok = false;
      c.reason = "the region does not reach the target";
    }
    if (c.ok && !valid.empty() && !within(r, valid)) {
      c.ok = false;
      c.reason = "the region leaves the disk the saddle is reflected in";
    }
    return c;
  };
  // The forced linear source in T, given in T's face frame: J (x - x0) at
  // T's corners, with its zero x0 at the target. The vertex values live in
  // the vertex frames, so each is carried back from T's frame by its corner
  // transport (the transport of Eq. 10 along the corner's first edge; 0 on
  // the plane). At a non-Euclidean vertex Eq. 10 turns the value further
  // along rays inside T, and per-vertex mirrors (a saddle on a curved mesh)
  // differ slightly between T's corners, both of which move the zero of the
  // field transformed back: x0 is corrected until faceZero of the final
  // field lands on the target (a few fixed-point steps).
  const Vec2 xt = faceLocal(m, T, target);
  const bool planar = m.isPlanar();
  const bool exact_zero = m.isLinearFace(T) && !A.mirrors;
  // Copies of W and V whose three values at T are set per candidate (the
  // fluxes across T's edges and T's zero only read those).
  VectorField probe = W;
  VectorField probe_back = V;
  auto setT = [&](const std::array<Vec2, 3>& w) {
    for (int c = 0; c < 3; ++c) probe.setValue(tv[c], w[c]);
  };
  auto zeroBack = [&](const std::array<Vec2, 3>& w) {
    for (int c = 0; c < 3; ++c) probe_back.setValue(tv[c], A.at(tv[c]).inverse() * w[c]);
    return faceZero(probe_back, T);
  };
  auto vertexValues = [&](const Mat2& J, const Vec2& x0) {
    std::array<Vec2, 3> w;
    for (int c = 0; c < 3; ++c) {
      w[c] = J * (m.cornerLocal(T, c) - x0);
      if (!planar)
        w[c] = rotationMatrix(m.cornerTransportCos(T, c), m.cornerTransportSin(T, c)).transpose() *
               w[c];
    }
    return w;
  };
  auto forced = [&](const Mat2& J) {
    std::array<Vec2, 3> w = vertexValues(J, xt);
    if (exact_zero) return w;
    Vec2 x0 = xt;
    for (int it = 0; it < 8; ++it) {
      const Vec2 miss = xt - zeroBack(w);
      if (miss.norm() <= 1e-13 * m.meanEdgeLength()) break;
      x0 += miss;
      w = vertexValues(J, x0);
    }
    return w;
  };
  auto leavesT = [&](const std::array<Vec2, 3>& w) {
    setT(w);
    for (int c = 0; c < 3; ++c) {
      const Vec2 fl = halfedgeFlux(probe, 3 * T + c);
      if (!(fl.x() > 0 && fl.y() > 0)) return false;
    }
    return true;
  };
  // The singularity's own Jacobian (transformed), blended towards an
  // isotropic source until the flow leaves T on every edge and the Jacobian,
  // transformed back, keeps the singularity's type. On a curved mesh the
  // Jacobian is carried from the singularity's face frame into T's by the
  // rotation that takes the old face's e1, projected onto T's plane, to its
  // direction in T's frame (parallel transport to first order for a nearby
  // target; a conjugation by a rotation, which keeps the type).
  const Mat2 Ainv = A.inverseInFace(m, T);
  Mat2 Jw = s.jacobian / std::max(s.jacobian.norm(), 1e-300);
  if (!planar && f_old != T) {
    const Vec2 e = m.faceFrame(T).toLocal(m.faceFrame(f_old).e1);
    if (e.norm() > 1e-6) {
      const Mat2 P = rotationMatrix(e.x() / e.norm(), e.y() / e.norm());
      Jw = P * Jw * P.transpose();
    }
  }
  // On a curved mesh the type is that of the values T really gets (T's
  // vertices stay fixed from here on): Eq. 10's extra turn at non-Euclidean
  // vertices adds a little curl, which makes an isotropic source a focus, so
  // a mildly anisotropic source is tried next.
  const SingularityType original = sings[which].type;
  auto arrivingType = [&](const Mat2& J, const std::array<Vec2, 3>& w) {
    if (planar) return classifyJacobian(Ainv * J, o.singularities);
    const Vec2 z = zeroBack(w);
    return makeSingularity(probe_back, T, z, sings[which].index, o.singularities).type;
  };
  std::array<Vec2, 3> force = forced(Mat2::Identity());
  bool typed = false;
  // The first candidate that leaves T and arrives as another type of the
  // original's Conley class (keep_type off).
  std::optional<std::array<Vec2, 3>> same_class;
  auto consider = [&](const Mat2& J, bool keep_last) {
    const std::array<Vec2, 3> w = forced(J);
    if (!leavesT(w)) return false;
    if (keep_last) force = w;
    const SingularityType t = arrivingType(J, w);
    if (t == original) {
      force = w;
      return true;
    }
    if (!same_class && deliverable(t, original, o.keep_type)) same_class = w;
    return false;
  };
  // The original Jacobian, then the same-type path, in the original field's
  // frame of T (carried into W's).
  if (!o.keep_type) {
    const Mat2 A_T = Ainv.inverse();
    for (const Mat2& J0 : sameTypePath(Ainv * Jw, original)) {
      const Mat2 J = A_T * J0;
      if (consider(J / std::max(J.norm(), 1e-300), false)) {
        typed = true;
        break;
      }
    }
  }
  std::vector<Mat2> goals{Mat2::Identity() / std::sqrt(2.0)};
  if (!planar) {
    Mat2 D;
    D << 1.0, 0.0, 0.0, 0.5;
    goals.push_back(D / D.norm());
  }
  for (size_t g = 0; g < goals.size() && !typed; ++g) {
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      if (g > 0 && t == 0.0) continue;  // Jw itself was tried
      if (consider((1 - t) * Jw + t * goals[g], true)) {
        typed = true;
        break;
      }
    }
  }
  if (!typed && same_class) force = *same_class;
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
    // forced source instead. On the plane RegionSmoother::smoothPolar does
    // (same factorisation); it needs one frame for every vertex, so a curved
    // mesh uses polarExtension, which measures each angle against the radial
    // direction about the target in the vertex's own frame.
    if (!planar) {
      std::optional<VectorField> p = polarExtension(w, L, target);
      if (p && detail::regionIndicesAre(*p, r, {{T, 1}})) return p;
      return std::nullopt;
    }
    std::optional<VectorField> p = smoother.smoothPolar(w, target);
    if (p && detail::regionIndicesAre(*p, r, {{T, 1}})) return p;
    return std::nullopt;
  };
  detail::GammaResult g;
  for (size_t i = 0; i < o.capsule_radii.size(); ++i) {
    const double c = o.capsule_radii[i];
    if (!shared.capsules[i])
      shared.capsules[i] = detail::capsuleFaces(
          m, s.position, target, c > 0 ? std::max(c * dist, m.meanEdgeLength()) : 0.0);
    around = *shared.capsules[i];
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
  VectorField result = A.undo(V, g.field, changed);
  if (!detail::regionIndicesAre(result, g.region, {{T, sings[which].index}})) {
    out.reason = "transforming back left a singularity in the region";
    return out;
  }
  const Singularity moved =
      makeSingularity(result, T, faceZero(result, T), sings[which].index, o.singularities);
  if (!deliverable(moved.type, original, o.keep_type)) {
    out.reason = std::string("the moved singularity would become a ") + toString(moved.type);
    return out;
  }
  TopologicalEditResult& e = out.outcome;
  e.ok = true;
  if (moved.type != original) e.arrived_as = moved.type;
  e.field = std::move(result);
  e.region = std::move(g.region);
  e.changed_vertices = std::move(changed);
  e.gamma = g.gamma;
  return out;
}

// Fig. 12 on a curved mesh. Vertex frames of a surface are not correlated,
// so a global mirror is undefined (applyMatrix refuses it, and a mirror of a
// closed surface would add singularities of its own, §6.3). The saddle is
// reflected in a disk D about it and the target instead, with the
// construction of reflectField: the axis e1 of the face frame at D's centre
// (regionCenter), carried to D's vertices by parallel transport (vector heat
// method). The transport is computed on D alone (a mesh of D's faces, so its
// cost follows D's size, not the surface's; the angles are carried back into
// the surface's vertex frames, which coincide with the piece's except at D's
// boundary vertices, whose normals see only part of their fan). D is the
// disk the region growing is confined to, two edges wider, with its holes
// filled; on D's faces the reflected field turns the saddle into an index +1
// singularity, while across D's boundary reflected and unreflected values
// meet. Every region of the movement therefore stays inside D (growth is
// confined to D and a block leaving it is refused), and the compensating
// reflection uses the same axes on the changed vertices only.
struct SaddleDisk {
  std::vector<Mat2> mirrors;  // per vertex: identity off D
  FaceRegion disk;
  std::string reason;
};

SaddleDisk saddleDisk(const VectorField& field, const Singularity& s, int T, const Vec3& target,
                      const MoveOptions& o) {
  const Mesh& m = field.mesh();
  SaddleDisk out;
  const double span = std::max((s.position - target).norm(), m.meanEdgeLength());
  const double growth =
      o.max_region_radius > 0 ? o.max_region_radius : MoveOptions{}.max_region_radius;
  RegionSpec spec;
  spec.kind = RegionSpec::Kind::Disk;
  spec.center = 0.5 * (s.position + target);
  spec.radius = std::max(growth * span, 8 * m.meanEdgeLength()) + 2 * m.meanEdgeLength();
  const FaceRegion disk = fillHoles(m, regionFromSpec(m, spec));
  if (!disk.contains(s.point.face) || !disk.contains(T) ||
      !regionTopology(m, disk).simplyConnected()) {
    out.reason =
        "the disk about the saddle and the target that its reflection needs is not simply "
        "connected";
    return out;
  }
  // D as a mesh of its own.
  const std::vector<int> verts = regionVertices(m, disk);
  std::vector<int> local(m.numVertices(), -1);
  std::vector<Vec3> positions;
  for (int v : verts) {
    local[v] = static_cast<int>(positions.size());
    positions.push_back(m.position(v));
  }
  std::vector<Eigen::Vector3i> triangles;
  for (int f : disk.faces()) {
    const auto& t = m.face(f);
    triangles.emplace_back(local[t[0]], local[t[1]], local[t[2]]);
  }
  auto piece = std::make_shared<const Mesh>(std::move(positions), std::move(triangles));
  const SurfacePoint c = regionCenter(m, disk);
  SurfacePoint pc = c;
  pc.face = static_cast<int>(std::lower_bound(disk.faces().begin(), disk.faces().end(), c.face) -
                             disk.faces().begin());
  const std::vector<double> transport = VectorHeat(piece).transport(pc);
  out.mirrors.assign(m.numVertices(), Mat2::Identity());
  for (size_t i = 0; i < verts.size(); ++i) {
    const Vec3 axis = piece->vertexFrame(static_cast<int>(i))
                          .toWorld(Vec2(std::cos(transport[i]), std::sin(transport[i])));
    const Vec2 a = m.vertexFrame(verts[i]).toLocal(axis);
    out.mirrors[verts[i]] = mirrorMatrix(std::atan2(a.y(), a.x()));
  }
  out.disk = disk;
  return out;
}

}  // namespace

TopologicalEditResult moveSingularity(const VectorField& field,
                                      const std::vector<Singularity>& singularities, int which,
                                      const Vec3& target, const MoveOptions& options) {
  if (which < 0 || which >= static_cast<int>(singularities.size()))
    throw InvalidInputError("move: singularity " + std::to_string(which) + " is not in [0, " +
                            std::to_string(singularities.size()) + ")");
  const Mesh& m = field.mesh();
  const Singularity& s = singularities[which];
  const std::string name = std::string(toString(s.type)) + " at " + point(m, s.position);
  if (std::abs(s.index) != 1)
    return detail::failure(field, "move: the " + name + " has Poincaré index " +
                                      std::to_string(s.index) + ", not +1 or -1");
  if (!target.allFinite()) return detail::failure(field, "move: the target is not a finite point");
  // On the plane the target is a document point inside a triangle; on a mesh
  // a 3D point snapped to the nearest surface point (as design elements are).
  int T = -1;
  Vec3 on = target;
  if (m.isPlanar()) {
    T = locatePlanarFace(m, target);
    if (T < 0)
      return detail::failure(field,
                             "move: the target " + point(m, target) + " is outside the domain");
  } else {
    const SurfacePoint p = closestSurfacePoint(m, target);
    T = p.face;
    on = p.position(m);
  }
  for (int c = 0; c < 3; ++c)
    if (m.isBoundaryVertex(m.face(T)[c]))
      return detail::failure(
          field, "move: the target " + point(m, on) + " is in a triangle on the domain boundary");
  // A source forced at a point near T's boundary leaves T only if it is
  // almost isotropic, and on an edge or a vertex (round numbers on a grid
  // often are) its index goes to a neighbour: keep the target at least
  // options.target_margin (barycentric) inside T.
  const Vec3 inside = [&] {
    const auto& tv = m.face(T);
    const Vec3 b = barycentricOf(m, T, faceLocal(m, T, on));
    const double bmin = b.minCoeff(), margin = std::clamp(options.target_margin, 0.0, 0.3);
    if (bmin >= margin) return on;
    const double lambda = (margin - bmin) / (1.0 / 3.0 - bmin);
    const Vec3 c = (1 - lambda) * b + Vec3::Constant(lambda / 3.0);
    return Vec3(c[0] * m.position(tv[0]) + c[1] * m.position(tv[1]) + c[2] * m.position(tv[2]));
  }();
  // The transform that makes the singularity index +1: a saddle is mirrored
  // (Fig. 12) across e1 on the plane, in a disk on a curved mesh
  // (saddleDisk); sources, sinks, centers and foci need only the rotation.
  Working base;
  SaddleDisk disk;
  Mat2 J = s.jacobian;
  if (s.index < 0 && m.isPlanar()) {
    base.global = mirrorMatrix(0.0);
    J = base.global * J;
  } else if (s.index < 0) {
    disk = saddleDisk(field, s, T, inside, options);
    if (!disk.reason.empty())
      return detail::failure(
          field, "move: cannot move the " + name + " to " + point(m, on) + ": " + disk.reason);
    base.mirrors = &disk.mirrors;
    J = detail::singularitiesAt(base.apply(field), {s}, options.singularities)[0].jacobian;
  }
  // The tiny extra turn breaks ties of an exactly radial field (an element
  // placed on a vertex), along whose edges the flux would be exactly zero so
  // that region growing and the Conley index see tangencies everywhere.
  const double theta0 = sourceRotationAngle(J) + 1e-10;
  std::vector<double> angles{theta0};
  for (int k = 1; k <= options.extra_rotations; ++k) {
    angles.push_back(theta0 + k * std::numbers::pi / 8);
    angles.push_back(theta0 - k * std::numbers::pi / 8);
  }
  std::string reason;
  Shared shared = sharedRegions(m, singularities, which, inside, disk.disk, options);
  for (double theta : angles) {
    Working A = base;
    A.global = rotationMatrix(theta) * base.global;
    MoveAttempt a =
        moveTransformed(field, singularities, which, T, inside, A, disk.disk, shared, options);
    if (a.outcome.ok) {
      a.outcome.rotation = theta;
      a.outcome.reflected = s.index < 0;
      return std::move(a.outcome);
    }
    if (reason.empty()) reason = a.reason;
  }
  // The Conley checks run on the field turned (a saddle also mirrored) so that the singularity
  // is a source; a reason that names a source speaks of that field, which the user of a sink,
  // center or saddle must be told.
  if (conleyClass(s.type) != ConleyClass::Repeller && reason.find("source") != std::string::npos)
    reason += " (in the field turned so that the " + std::string(toString(s.type)) +
              " is a source, as the paper's section 5.3 moves it)";
  return detail::failure(field,
                         "move: cannot move the " + name + " to " + point(m, on) + ": " + reason);
}

}  // namespace vfd
