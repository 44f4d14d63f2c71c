#include "vfd/core/analysis/separatrices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

// Cash-Karp (1990) embedded Runge-Kutta 4(5) coefficients.
constexpr double kA21 = 1.0 / 5;
constexpr double kA31 = 3.0 / 40, kA32 = 9.0 / 40;
constexpr double kA41 = 3.0 / 10, kA42 = -9.0 / 10, kA43 = 6.0 / 5;
constexpr double kA51 = -11.0 / 54, kA52 = 5.0 / 2, kA53 = -70.0 / 27, kA54 = 35.0 / 27;
constexpr double kA61 = 1631.0 / 55296, kA62 = 175.0 / 512, kA63 = 575.0 / 13824,
                 kA64 = 44275.0 / 110592, kA65 = 253.0 / 4096;
constexpr double kB1 = 37.0 / 378, kB3 = 250.0 / 621, kB4 = 125.0 / 594, kB6 = 512.0 / 1771;
constexpr double kE1 = kB1 - 2825.0 / 27648, kE3 = kB3 - 18575.0 / 48384,
                 kE4 = kB4 - 13525.0 / 55296, kE5 = -277.0 / 14336, kE6 = kB6 - 1.0 / 4;

bool attracts(SingularityType t, bool forward) {
  switch (t) {
    case SingularityType::Sink:
    case SingularityType::AttractingFocus:
      return forward;
    case SingularityType::Source:
    case SingularityType::RepellingFocus:
      return !forward;
    case SingularityType::CwCenter:
    case SingularityType::CcwCenter:
    case SingularityType::Degenerate:
      return true;
    case SingularityType::Saddle:
      return false;
  }
  return false;
}

// Corner j, k of the edge opposite corner i, and the point on it that the
// barycentric coordinates b project to (parameter t from j to k).
struct EdgePoint {
  int halfedge;
  double t;
};

EdgePoint edgePointOpposite(int f, int i, const Vec3& b) {
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  const double bj = std::max(0.0, b[j]), bk = std::max(0.0, b[k]);
  const double s = bj + bk;
  return {3 * f + j, s > 0 ? bk / s : 0.5};
}

Vec2 edgeLocal(const Mesh& m, int h, double t) {
  const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
  const Vec2& a = m.cornerLocal(f, c);
  return a + t * (m.cornerLocal(f, (c + 1) % 3) - a);
}

// Exit of the segment from bx (inside, barycentric) to by: the corner whose
// coordinate first reaches zero and the segment fraction there, or -1.
int segmentExit(const Vec3& bx, const Vec3& by, double& tau) {
  int exit = -1;
  tau = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (by[i] >= 0) continue;
    const double t = bx[i] <= 0 ? 0.0 : bx[i] / (bx[i] - by[i]);
    if (t < tau || exit < 0) {
      tau = t;
      exit = i;
    }
  }
  return exit;
}

// Distance from corner i of face f to the line of the opposite edge.
double altitudeOf(const Mesh& m, int f, int i) {
  const Vec2& pi = m.cornerLocal(f, i);
  const Vec2& pj = m.cornerLocal(f, (i + 1) % 3);
  const Vec2& pk = m.cornerLocal(f, (i + 2) % 3);
  const Vec2 e = pk - pj, w = pi - pj;
  return std::abs(e.x() * w.y() - e.y() * w.x()) / e.norm();
}

// The step length at which a step ends on the edge approached: the root of
// the edge's barycentric coordinate g (positive inside) along the step
// length. The secant through the last two lengths tried converges fastest
// where g is smooth; g has kinks where a stage's point leaves the face (the
// field beyond it is extrapolated), so a secant step that leaves the bracket
// (the longest length found inside, s_in, g_in >= 0, and the shortest beyond,
// s_out, g_out < 0) is replaced by regula falsi within it.
struct EdgeLanding {
  int corner = -1;  // corner opposite the edge approached; -1: none
  double s_in = 0, g_in = 0, s_out = 0, g_out = 0;
  double s_last = 0, g_last = 0, s_prev = 0, g_prev = 0;  // the last two tried
  double next() const {
    const double s = s_last - g_last * (s_last - s_prev) / (g_last - g_prev);
    if (s > s_in && s < s_out) return s;
    return s_out - g_out * (s_out - s_in) / (g_out - g_in);
  }
  void tried(double s, double g) {
    s_prev = s_last;
    g_prev = g_last;
    s_last = s;
    g_last = g;
  }
  // A step of length s ended beyond the edge of corner i with coordinate g
  // there; g0: the coordinate at the step's start. Returns the next length.
  double beyond(int i, double s, double g, double g0) {
    if (corner != i) {
      corner = i;
      s_in = 0.0;
      g_in = g0;
      s_last = 0.0;
      g_last = g0;
    }
    s_out = s;
    g_out = g;
    tried(s, g);
    return next();
  }
  // A step of length s ended inside, with coordinate g > 0.
  double inside(double s, double g) {
    s_in = s;
    g_in = g;
    tried(s, g);
    return next();
  }
};

}  // namespace

StreamlineTracer::StreamlineTracer(const VectorField& field,
                                   const std::vector<Singularity>& singularities,
                                   const TraceOptions& options)
    : field_(field), sings_(singularities), opt_(options) {
  const Mesh& m = field.mesh();
  edge_ = m.meanEdgeLength() > 0 ? m.meanEdgeLength() : 1.0;
  tol_ = opt_.tolerance * edge_;
  landing_ = opt_.edge_landing * edge_;
  max_length_ = opt_.max_length > 0 ? opt_.max_length : 4.0 * m.bboxDiagonal();
  double vmax = 0;
  for (const auto& v : field.values()) vmax = std::max(vmax, v.norm());
  stall_ = opt_.stall_speed * vmax;
  for (size_t i = 0; i < sings_.size(); ++i)
    face_sing_.emplace_back(sings_[i].point.face, static_cast<int>(i));
  std::sort(face_sing_.begin(), face_sing_.end());
  // The trace looks up 4 faces per step: a table instead of a binary search.
  face_first_sing_.assign(m.numFaces(), -1);
  for (size_t q = face_sing_.size(); q-- > 0;)
    face_first_sing_[face_sing_[q].first] = static_cast<int>(q);
}

Vec3 StreamlineTracer::world(int f, const Vec2& x) const {
  const Mesh& m = field_.mesh();
  return m.position(m.face(f)[0]) + m.faceFrame(f).toWorld(x);
}

Vec2 StreamlineTracer::direction(int f, const Vec2& x, double sign, bool& ok) const {
  const Vec2 v = field_.evaluateLocal(f, x);
  const double n = v.norm();
  if (!(n > stall_)) {
    ok = false;
    return Vec2::Zero();
  }
  return (sign / n) * v;
}

bool StreamlineTracer::moveStraight(int& f, Vec2& x, const Vec2& d0) const {
  const Mesh& m = field_.mesh();
  Vec2 d = d0;
  for (int hop = 0; hop < 256; ++hop) {
    const Vec2 y = x + d;
    const Vec3 bx = barycentricOf(m, f, x), by = barycentricOf(m, f, y);
    double tau;
    const int exit = segmentExit(bx, by, tau);
    if (exit < 0) {
      x = y;
      return true;
    }
    const EdgePoint ep = edgePointOpposite(f, exit, bx + tau * (by - bx));
    const int tw = m.twin(ep.halfedge);
    if (tw < 0) return false;
    const int g = Mesh::faceOf(tw);
    // Unfold: rotate the remaining displacement so the shared edge keeps its
    // direction (tail -> head of ep.halfedge).
    const int c = Mesh::cornerOf(ep.halfedge);
    const Vec2 ef = (m.cornerLocal(f, (c + 1) % 3) - m.cornerLocal(f, c)).normalized();
    const int cg = Mesh::cornerOf(tw);
    const Vec2 eg = (m.cornerLocal(g, cg) - m.cornerLocal(g, (cg + 1) % 3)).normalized();
    const double cs = ef.dot(eg), sn = ef.x() * eg.y() - ef.y() * eg.x();
    const Vec2 rest = (1.0 - tau) * d;
    d = Vec2(cs * rest.x() - sn * rest.y(), sn * rest.x() + cs * rest.y());
    x = edgeLocal(m, tw, 1.0 - ep.t);
    f = g;
  }
  return true;
}

Trajectory StreamlineTracer::trace(int f, const Vec2& x0, bool forward, int ignore) const {
  const Mesh& m = field_.mesh();
  const double sign = forward ? 1.0 : -1.0;
  Trajectory out;
  Vec2 x = x0;
  out.points.push_back(world(f, x));
  out.faces.push_back(f);
  const double hmin = opt_.min_step * edge_, hmax = opt_.max_step * edge_;
  const double snap = 1e-9 * edge_;
  const double capture = opt_.capture_radius * edge_;
  double h = std::clamp(opt_.initial_step * edge_, hmin, hmax);
  double cap = std::numeric_limits<double>::infinity();
  int approach = 0, immediate = 0;
  bool moved = false;  // an accepted step since the last edge crossing
  bool ignoring = ignore >= 0;
  // Per directed half-edge: last crossing parameter and the gap to the one
  // before (-1: none yet).
  std::unordered_map<int, std::pair<double, double>> crossings;
  Vec2 k1 = Vec2::Zero();  // the first stage at (f, x) while k1_valid
  bool k1_valid = false, k1_ok = true;
  EdgeLanding landing;

  auto singularityIn = [&](int face, int& first) {
    first = face_first_sing_[face];
    return first >= 0;
  };
  auto finish = [&](Separatrix::End e, int s) {
    out.end = e;
    out.end_singularity = s >= 0 ? sings_[s].id : -1;
    if (s >= 0) {
      out.points.push_back(sings_[s].position);
      out.faces.push_back(sings_[s].point.face);
    }
  };

  for (int iter = 0;; ++iter) {
    if (iter >= opt_.max_steps || out.length >= max_length_) {
      finish(Separatrix::End::MaxLength, -1);
      return out;
    }
    // Targets.
    if (!face_sing_.empty()) {
      const Vec3 p = world(f, x);
      if (ignoring && (p - sings_[ignore].position).norm() > 2 * capture) ignoring = false;
      int hit = -1;
      int first;
      for (int k = 0; k < 4 && hit < 0; ++k) {
        const int face = k == 0 ? f : m.adjacentFace(3 * f + k - 1);
        if (face < 0 || !singularityIn(face, first)) continue;
        for (size_t q = first; q < face_sing_.size() && face_sing_[q].first == face; ++q) {
          const int s = face_sing_[q].second;
          if (ignoring && s == ignore) continue;
          if ((k == 0 && attracts(sings_[s].type, forward)) ||
              (p - sings_[s].position).norm() <= capture) {
            hit = s;
            break;
          }
        }
      }
      if (hit >= 0) {
        finish(Separatrix::End::Singularity, hit);
        return out;
      }
    }
    // One Cash-Karp step of length hu. Its first stage is the direction at
    // the step's start: a step retried from the same point (rejected, or
    // shortened to end on the face's edge) reuses it.
    const double hu = std::min(h, cap);
    if (!k1_valid) {
      k1_ok = true;
      k1 = direction(f, x, sign, k1_ok);
      k1_valid = true;
    }
    bool ok = k1_ok;
    const Vec2 k2 = direction(f, x + hu * kA21 * k1, sign, ok);
    const Vec2 k3 = direction(f, x + hu * (kA31 * k1 + kA32 * k2), sign, ok);
    const Vec2 k4 = direction(f, x + hu * (kA41 * k1 + kA42 * k2 + kA43 * k3), sign, ok);
    const Vec2 k5 =
        direction(f, x + hu * (kA51 * k1 + kA52 * k2 + kA53 * k3 + kA54 * k4), sign, ok);
    const Vec2 k6 = direction(
        f, x + hu * (kA61 * k1 + kA62 * k2 + kA63 * k3 + kA64 * k4 + kA65 * k5), sign, ok);
    if (!ok) {
      finish(Separatrix::End::Stalled, -1);
      return out;
    }
    const Vec2 y = x + hu * (kB1 * k1 + kB3 * k3 + kB4 * k4 + kB6 * k6);
    const double err = (hu * (kE1 * k1 + kE3 * k3 + kE4 * k4 + kE5 * k5 + kE6 * k6)).norm();
    if (err > tol_) {
      ++out.rejected_steps;
      if (hu <= hmin) {
        finish(Separatrix::End::Stalled, -1);
        return out;
      }
      h = std::max(hmin, hu * std::max(0.2, 0.9 * std::pow(tol_ / err, 0.25)));
      cap = std::numeric_limits<double>::infinity();
      landing = EdgeLanding{};
      continue;
    }
    const Vec3 bx = barycentricOf(m, f, x), by = barycentricOf(m, f, y);
    double tau;
    int exit = by.minCoeff() >= -1e-12 ? -1 : segmentExit(bx, by, tau);
    // A shortened step that stopped short of the edge it approaches: within
    // edge_landing it is on the edge (the point is moved onto it); else the
    // edge lies between this length and the overshooting one.
    bool landed = false;
    if (exit < 0 && landing.corner >= 0) {  // (never with edge_landing 0)
      const double gap = by[landing.corner] * altitudeOf(m, f, landing.corner);
      if (gap <= landing_) {
        landed = true;
        exit = landing.corner;
      } else if (approach < 8) {
        cap = landing.inside(hu, by[landing.corner]);
        ++approach;
        continue;
      }
    }
    if (exit < 0) {
      // Accepted inside the face.
      ++out.accepted_steps;
      out.max_error = std::max(out.max_error, err);
      out.length += (y - x).norm();
      x = y;
      k1_valid = false;
      moved = true;
      out.points.push_back(world(f, x));
      out.faces.push_back(f);
      if (hu == h)
        h = std::min(hmax, h * std::min(5.0, 0.9 * std::pow(tol_ / std::max(err, 1e-300), 0.2)));
      cap = std::numeric_limits<double>::infinity();
      approach = 0;
      landing = EdgeLanding{};
      immediate = 0;
      continue;
    }
    const double to_edge = landed ? (y - x).norm() : tau * (y - x).norm();
    if (!landed && to_edge > snap && approach < 8 &&
        (landing_ <= 0.0 || -by[exit] * altitudeOf(m, f, exit) > landing_)) {
      // Shorten the step to end on the edge (within edge_landing; with 0, the
      // chord's fraction to the edge, accepting the steps that stop short,
      // until the step's start is on the edge).
      cap = landing_ > 0.0 ? landing.beyond(exit, hu, by[exit], bx[exit]) : hu * tau;
      ++approach;
      continue;
    }
    // At the edge: put the exit point onto it and cross.
    const EdgePoint ep = edgePointOpposite(f, exit, landed ? by : Vec3(bx + tau * (by - bx)));
    const Vec2 q = edgeLocal(m, ep.halfedge, ep.t);
    if (to_edge > snap) {
      ++out.accepted_steps;
      out.max_error = std::max(out.max_error, err);
      moved = true;
    }
    // Crossings without any progress (hopping around a vertex or along an
    // edge the flow is tangent to) are limited.
    immediate = moved ? 0 : immediate + 1;
    if (immediate > 32) {
      finish(Separatrix::End::Stalled, -1);
      return out;
    }
    moved = false;
    out.length += (q - x).norm();
    x = q;
    k1_valid = false;
    if (to_edge > snap) {
      out.points.push_back(world(f, x));
      out.faces.push_back(f);
    }
    cap = std::numeric_limits<double>::infinity();
    approach = 0;
    landing = EdgeLanding{};
    const int tw = m.twin(ep.halfedge);
    if (tw < 0) {
      if (to_edge <= snap) {
        out.points.back() = world(f, x);
        out.faces.back() = f;
      }
      finish(Separatrix::End::Boundary, -1);
      return out;
    }
    if (immediate == 0) {
      auto [it, fresh] = crossings.emplace(ep.halfedge, std::make_pair(ep.t, -1.0));
      if (!fresh) {
        const double len = (m.cornerLocal(f, (Mesh::cornerOf(ep.halfedge) + 1) % 3) -
                            m.cornerLocal(f, Mesh::cornerOf(ep.halfedge)))
                               .norm();
        const double gap = std::abs(it->second.first - ep.t) * len;
        const double prev_gap = it->second.second;
        if (gap <= opt_.loop_tolerance * edge_) {
          // Closed, unless the crossings still creep towards a cycle: with
          // gaps shrinking by rho per turn the cycle is about
          // gap * rho / (1 - rho) away.
          const double rho = prev_gap > 0 ? gap / prev_gap : 1.0;
          if (rho >= 1.0 || gap * rho / (1.0 - rho) <= opt_.loop_closure * edge_) {
            finish(Separatrix::End::Loop, -1);
            return out;
          }
        }
        it->second = {ep.t, gap};
      }
    }
    const int g = Mesh::faceOf(tw);
    x = edgeLocal(m, tw, 1.0 - ep.t);
    f = g;
  }
}

std::vector<Separatrix> traceSeparatrices(const VectorField& field,
                                          const std::vector<Singularity>& singularities,
                                          const SeparatrixOptions& options) {
  const Mesh& m = field.mesh();
  StreamlineTracer tracer(field, singularities, options.trace);
  std::vector<int> saddles;
  for (const auto& s : singularities)
    if (s.type == SingularityType::Saddle)
      saddles.push_back(static_cast<int>(&s - singularities.data()));
  std::vector<Separatrix> out(4 * saddles.size());
  const double offset = options.seed_offset * (m.meanEdgeLength() > 0 ? m.meanEdgeLength() : 1.0);
  parallelChunks(
      static_cast<long long>(out.size()), options.threads,
      [&](long long b, long long e, int) {
        for (long long i = b; i < e; ++i) {
          const Singularity& s = singularities[saddles[i / 4]];
          const int which = static_cast<int>(i % 4);
          Separatrix& sep = out[i];
          sep.saddle = s.id;
          sep.kind = which < 2 ? Separatrix::Kind::Outgoing : Separatrix::Kind::Incoming;
          const Frame& fr = m.faceFrame(s.point.face);
          const Vec2 dir = fr.toLocal(which < 2 ? s.outgoing : s.incoming);
          const double sgn = which % 2 == 0 ? 1.0 : -1.0;
          int f = s.point.face;
          Vec2 x = s.point.local(m);
          sep.points.push_back(s.position);
          sep.faces.push_back(f);
          if (!tracer.moveStraight(f, x, sgn * offset * dir)) {
            sep.end = Separatrix::End::Boundary;
            continue;
          }
          Trajectory t = tracer.trace(f, x, which < 2, saddles[i / 4]);
          sep.points.insert(sep.points.end(), t.points.begin(), t.points.end());
          sep.faces.insert(sep.faces.end(), t.faces.begin(), t.faces.end());
          sep.end = t.end;
          sep.end_singularity = t.end_singularity;
          sep.length = t.length + offset;
        }
      },
      4);
  return out;
}

}  // namespace vfd
