#include "vfd/core/editing/cancellation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "editing/topological_editing.hpp"
#include "vfd/core/editing/matrix_actions.hpp"
#include "vfd/core/editing/region_growing.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

std::string where(const Singularity& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s at (%.4g, %.4g, %.4g)", toString(s.type), s.position.x(),
                s.position.y(), s.position.z());
  return buf;
}

void checkIndex(const std::vector<Singularity>& s, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(s.size()))
    throw InvalidInputError(std::string("cancel: ") + what + " singularity " + std::to_string(i) +
                            " is not in [0, " + std::to_string(s.size()) + ")");
}

double traceLength(const Mesh& m, const CancelOptions& o, double pair_distance) {
  if (o.max_separatrix_length > 0) return o.max_separatrix_length;
  return std::min(0.25 * m.bboxDiagonal(), 4.0 * pair_distance);
}

// Singular faces and index sum of the list, as poincareIndices would report
// them; face_index stays empty (the Conley checks read singular_faces only,
// and a mesh-sized array per rotation is not free).
PoincareIndexResult indicesOf(const std::vector<Singularity>& sings) {
  PoincareIndexResult r;
  for (const auto& s : sings) {
    r.singular_faces.push_back(s.point.face);
    r.index_sum += s.index;
  }
  std::sort(r.singular_faces.begin(), r.singular_faces.end());
  return r;
}

struct CancelAttempt {
  TopologicalEditResult outcome;
  bool orbit = false;  // a connecting orbit was found in the rotated field
  std::string reason;
};

// The face sets of a pair that do not depend on the rotation tried (only on
// the singularities' faces and positions), built on first use and shared by
// every rotation: the region growing may enter (growthFaces) and, per
// capsule radius c, R's extra faces: the pair's triangles and, for c > 0, a
// capsule of disks of radius c * |s+ - s-| about s+, the midpoint and s-.
class PairFaces {
 public:
  PairFaces(const Mesh& m, const std::vector<Singularity>& sings, int plus, int saddle,
            const CancelOptions& o)
      : m_(m),
        sings_(sings),
        plus_(plus),
        saddle_(saddle),
        o_(o),
        capsules_(o.capsule_radii.size()) {}

  const FaceRegion& allowed() {
    if (!allowed_) {
      const Singularity &sp = sings_[plus_], &sm = sings_[saddle_];
      const double pair = std::max((sp.position - sm.position).norm(), m_.meanEdgeLength());
      allowed_ = detail::growthFaces(
          m_, sings_, {sp.point.face, sm.point.face}, sp.position, sm.position,
          o_.max_region_radius > 0 ? std::max(o_.max_region_radius * pair, 8 * m_.meanEdgeLength())
                                   : 0);
    }
    return *allowed_;
  }

  const FaceRegion& capsule(size_t k) {
    if (!capsules_[k]) {
      const Singularity &sp = sings_[plus_], &sm = sings_[saddle_];
      const double c = o_.capsule_radii[k];
      const double dist = std::max((sp.position - sm.position).norm(), m_.meanEdgeLength());
      FaceRegion r = detail::capsuleFaces(m_, sp.position, sm.position,
                                          c > 0 ? std::max(c * dist, m_.meanEdgeLength()) : 0.0);
      r.insert(sp.point.face);
      r.insert(sm.point.face);
      capsules_[k] = std::move(r);
    }
    return *capsules_[k];
  }

 private:
  const Mesh& m_;
  const std::vector<Singularity>& sings_;
  int plus_, saddle_;
  const CancelOptions& o_;
  std::optional<FaceRegion> allowed_;
  std::vector<std::optional<FaceRegion>> capsules_;
};

// The connecting orbit in field W (singularities ws): the incoming
// separatrix of the saddle that, traced backward to its end, reaches the +1
// singularity without leaving `allowed`, the faces the regions about the
// pair may use (an orbit outside them cannot lie inside any R). Traced with
// the caller's trace options only, not the shorter traceLength of N: an
// orbit that spirals out of a focus is much longer than the pair's distance.
std::optional<Trajectory> connectingOrbit(const VectorField& W, const std::vector<Singularity>& ws,
                                          int plus, int saddle, const FaceRegion& allowed,
                                          const CancelOptions& o) {
  const StreamlineTracer tracer(W, ws, o.trace);
  for (double sign : {1.0, -1.0}) {
    Trajectory t =
        detail::traceFromSaddle(tracer, W, ws[saddle], saddle, ws[saddle].incoming, sign, false);
    if (t.end != Separatrix::End::Singularity || t.end_singularity != ws[plus].id) continue;
    if (std::all_of(t.faces.begin(), t.faces.end(), [&](int f) { return allowed.contains(f); }))
      return t;
  }
  return std::nullopt;
}

// Blocks about the pair, for pairs the flow construction cannot isolate: a
// pair a face or two apart (the extras of fields whose elements crowd each
// other), where Omega(M) ∩ Omega^-1(N) degenerates to a face set with holes
// or corners, or an orbit that leaves the disk the growth is held to. The
// candidates are disks about the pair (capsules, detail::capsuleFaces), then
// tubes about the traced connecting orbit (detail::tubeFaces: a curved orbit
// leaves disks centred on the straight segment), smallest first. Each is cut
// to allowed, taken as the component holding both faces with holes without
// another singularity filled, checked by the same Conley conditions and
// smoothed as the gamma search's candidates. Only tried when the connecting
// orbit exists.
detail::GammaResult orbitBlock(
    const Mesh& m, const Singularity& sp, const Singularity& sm, const Trajectory& orbit,
    const FaceRegion& allowed, const PoincareIndexResult& idx, const CancelOptions& o,
    const std::function<ConleyCheck(const FaceRegion&)>& check,
    const std::function<std::optional<VectorField>(const FaceRegion&)>& attempt) {
  detail::GammaResult out;
  const int fp = sp.point.face, fm = sm.point.face;
  const double h = m.meanEdgeLength();
  const double pair = std::max((sp.position - sm.position).norm(), h);
  std::vector<int> others;
  for (int f : idx.singular_faces)
    if (f != fp && f != fm) others.push_back(f);
  const std::vector<double> disk_scales{0.75, 1.25, 2.0, 3.0};
  const size_t count = disk_scales.size() + o.tube_radii.size();
  FaceRegion previous(m.numFaces());
  for (size_t k = 0; k < count; ++k) {
    FaceRegion candidate(m.numFaces());
    if (k < disk_scales.size()) {
      candidate = detail::capsuleFaces(m, sp.position, sm.position, disk_scales[k] * pair);
      candidate.insert(fp);
      candidate.insert(fm);
    } else {
      const double c = o.tube_radii[k - disk_scales.size()];
      candidate = detail::tubeFaces(m, orbit, std::max(c * pair, 2 * h));
    }
    FaceRegion r = connectedComponent(m, candidate.intersection(allowed), fp);
    if (!r.contains(fm)) continue;
    r = fillHoles(m, r, others);
    if (r == previous) continue;
    previous = r;
    const ConleyCheck c = check(r);
    if (!c.ok) {
      out.last_reason = c.reason;
      continue;
    }
    if (std::optional<VectorField> f = attempt(r)) {
      out.ok = true;
      out.gamma = 0.0;
      out.region = std::move(r);
      out.field = std::move(*f);
      return out;
    }
    out.last_reason = "smoothing the region left a singularity in it";
  }
  return out;
}

// PairCancellation in the field rotated by theta.
CancelAttempt cancelRotated(const VectorField& V, const std::vector<Singularity>& sings, int plus,
                            int saddle, double theta, const CancelOptions& o, PairFaces& faces) {
  CancelAttempt out;
  const Mesh& m = V.mesh();
  const Mat2 A = rotationMatrix(theta);
  const VectorField W = applyMatrix(V, A);
  const std::vector<Singularity> ws = detail::singularitiesAt(W, sings, o.singularities);
  const Singularity& sp = ws[plus];
  const Singularity& sm = ws[saddle];
  if (sm.type != SingularityType::Saddle) {
    out.reason = "the index -1 singularity is degenerate (no separatrix directions)";
    return out;
  }
  TraceOptions topt = o.trace;
  topt.max_length = traceLength(m, o, (sp.position - sm.position).norm());
  const StreamlineTracer tracer(W, ws, topt);
  // Connecting orbit: an incoming separatrix of the saddle comes from s+.
  const FaceRegion& allowed = faces.allowed();
  const std::optional<Trajectory> orbit = connectingOrbit(W, ws, plus, saddle, allowed, o);
  out.orbit = orbit.has_value();
  const int fp = sp.point.face, fm = sm.point.face;
  const FlowRegionGrower grower(W, allowed);
  const FaceRegion omega = grower.grow({fp}, FlowDirection::Forward, allowed);
  const PoincareIndexResult idx = indicesOf(ws);
  auto check_plain = [&](const FaceRegion& r) {
    return checkConleyConditions(W, idx, r, {fp, fm}, BlockKind::Trivial);
  };
  auto attempt = [&](const FaceRegion& r) -> std::optional<VectorField> {
    const RegionSmoother smoother(V.meshPtr(), r);
    VectorField s = smoother.smooth(W);
    if (detail::regionIndicesAre(s, r, {})) return s;
    // The vector Laplacian left a zero: the polar extension of the same
    // boundary values (same factorisation) has none when the boundary turns
    // smoothly.
    std::optional<VectorField> p = smoother.smoothPolar(W);
    if (p && detail::regionIndicesAre(*p, r, {})) return p;
    return std::nullopt;
  };
  auto finish = [&](const detail::GammaResult& g) {
    const std::vector<int> free = interiorVertices(m, g.region);
    VectorField result = detail::writeBack(V, g.field, free, A.transpose());
    if (!detail::regionIndicesAre(result, g.region, {})) {
      out.reason = "the compensating rotation left a singularity in the region";
      return false;
    }
    TopologicalEditResult& e = out.outcome;
    e.ok = true;
    e.field = std::move(result);
    e.region = g.region;
    e.changed_vertices = free;
    e.rotation = theta;
    e.gamma = g.gamma;
    return true;
  };
  auto orbitBlocks = [&]() {
    return orbitBlock(m, sp, sm, *orbit, allowed, idx, o, check_plain, attempt);
  };
  if (!omega.contains(fm)) {
    out.reason = "the saddle is not in the forward image of the source (no connecting orbit)";
    // The traced orbit may leave the disk the growth is held to, or cross
    // faces whose exit edges the growth does not follow: the blocks about
    // the orbit need neither.
    if (out.orbit) {
      const detail::GammaResult d = orbitBlocks();
      if (d.ok) finish(d);
    }
    return out;
  }
  const Trajectory s1 = detail::traceFromSaddle(tracer, W, sm, saddle, sm.outgoing, 1.0, true);
  const Trajectory s2 = detail::traceFromSaddle(tracer, W, sm, saddle, sm.outgoing, -1.0, true);
  // R always holds the pair's triangles (in the exact intersection the
  // source and the saddle may sit on its boundary) and, for c > 0, a capsule
  // of faces around the pair (PairFaces::capsule). Larger capsules give
  // rounder regions, whose smoothing removes the pair more reliably, but
  // cost more to smooth; smaller ones avoid other singularities. Each c runs
  // its own gamma search, in the order of CancelOptions::capsule_radii.
  const FaceRegion* around = nullptr;
  detail::Block last;  // the latest candidate: the check reuses its structure
  auto region_for = [&](double gamma) {
    last = detail::blockWithStructure(m, grower, omega, allowed, s1, s2, fm, gamma, *around, fp,
                                      idx.singular_faces, o.fill_holes);
    return last.region;
  };
  auto check = [&](const FaceRegion& r) {
    if (r == last.region)
      return checkConleyConditions(W, idx, r, last.structure, {fp, fm}, BlockKind::Trivial);
    return check_plain(r);
  };
  detail::GammaResult g;
  for (size_t k = 0; k < o.capsule_radii.size(); ++k) {
    around = &faces.capsule(k);
    g = detail::gammaSearch(o.delta, region_for, check, attempt);
    if (g.ok) break;
    if (out.reason.empty()) out.reason = g.last_reason;
  }
  if (!g.ok && out.orbit) g = orbitBlocks();
  if (!g.ok) return out;
  finish(g);
  return out;
}

}  // namespace

int nearestSingularity(const std::vector<Singularity>& singularities, const Vec3& position) {
  int best = -1;
  double bd = 0;
  for (int i = 0; i < static_cast<int>(singularities.size()); ++i) {
    const double d = (singularities[i].position - position).squaredNorm();
    if (best < 0 || d < bd) {
      best = i;
      bd = d;
    }
  }
  return best;
}

TopologicalEditResult cancelPair(const VectorField& field,
                                 const std::vector<Singularity>& singularities, int a, int b,
                                 const CancelOptions& options) {
  checkIndex(singularities, a, "first");
  checkIndex(singularities, b, "second");
  const Singularity& sa = singularities[a];
  const Singularity& sb = singularities[b];
  if (a == b) return detail::failure(field, "cancel: both positions name the " + where(sa));
  if (sa.index + sb.index != 0 || std::abs(sa.index) != 1)
    return detail::failure(field, "cancel: the " + where(sa) + " and the " + where(sb) +
                                      " do not have Poincaré indices +1 and -1");
  const int plus = sa.index > 0 ? a : b;
  const int saddle = plus == a ? b : a;
  const double theta0 = sourceRotationAngle(singularities[plus].jacobian);
  std::vector<double> angles{theta0};
  for (int k = 1; k <= options.extra_rotations; ++k) {
    angles.push_back(theta0 + k * std::numbers::pi / 8);
    angles.push_back(theta0 - k * std::numbers::pi / 8);
  }
  bool orbit = false;
  std::string first_reason;
  PairFaces faces(field.mesh(), singularities, plus, saddle, options);
  for (double theta : angles) {
    CancelAttempt t = cancelRotated(field, singularities, plus, saddle, theta, options, faces);
    if (t.outcome.ok) return std::move(t.outcome);
    orbit = orbit || t.orbit;
    if (first_reason.empty()) first_reason = t.reason;
  }
  const std::string pair =
      "the " + where(singularities[saddle]) + " and the " + where(singularities[plus]);
  if (!orbit)
    return detail::failure(
        field, "cancel: no connecting orbit between " + pair + " (" + first_reason + ")");
  return detail::failure(field, "cancel: no valid region for " + pair + ": " + first_reason);
}

TopologicalEditResult cancelWithPartner(const VectorField& field,
                                        const std::vector<Singularity>& singularities, int a,
                                        const CancelOptions& options) {
  checkIndex(singularities, a, "named");
  const Singularity& s = singularities[a];
  if (std::abs(s.index) != 1)
    return detail::failure(field, "cancel: the " + where(s) + " has Poincaré index " +
                                      std::to_string(s.index) + ", not +1 or -1");
  std::vector<std::pair<double, int>> cand;
  for (int i = 0; i < static_cast<int>(singularities.size()); ++i)
    if (singularities[i].index == -s.index)
      cand.emplace_back((singularities[i].position - s.position).squaredNorm(), i);
  std::sort(cand.begin(), cand.end());
  if (cand.size() > static_cast<size_t>(std::max(options.max_partners, 1)))
    cand.resize(std::max(options.max_partners, 1));
  if (cand.empty())
    return detail::failure(field, "cancel: no singularity of index " + std::to_string(-s.index) +
                                      " to cancel the " + where(s) + " with");
  TopologicalEditResult best;
  std::string reason;
  for (const auto& [d, i] : cand) {
    TopologicalEditResult e = cancelPair(field, singularities, a, i, options);
    if (e.ok && (!best.ok || e.region.size() < best.region.size())) {
      best = std::move(e);
      best.partner = i;
    } else if (!e.ok && reason.empty()) {
      reason = e.message;
    }
  }
  if (best.ok) return best;
  return detail::failure(field, "cancel: no partner of the " + where(s) + " among the " +
                                    std::to_string(cand.size()) +
                                    " nearest works; nearest: " + reason);
}

bool hasConnectingOrbit(const VectorField& field, const std::vector<Singularity>& singularities,
                        int plus, int saddle, const CancelOptions& options) {
  checkIndex(singularities, plus, "+1");
  checkIndex(singularities, saddle, "saddle");
  const double theta = sourceRotationAngle(singularities[plus].jacobian);
  const VectorField W = applyMatrix(field, rotationMatrix(theta));
  const std::vector<Singularity> ws =
      detail::singularitiesAt(W, singularities, options.singularities);
  if (ws[saddle].type != SingularityType::Saddle) return false;
  PairFaces faces(field.mesh(), singularities, plus, saddle, options);
  return connectingOrbit(W, ws, plus, saddle, faces.allowed(), options).has_value();
}

}  // namespace vfd
