#pragma once
// Streamline tracing and separatrices (paper §4.2, §6.2.2).
//
// Trajectories are traced with Cash-Karp RK45 (embedded 4th/5th order,
// adaptive step) on the unit direction field V/|V|, so the parameter is arc
// length. Each step is computed in the face-local coordinates of the current
// face with VectorField::evaluateLocal; a step is accepted only when its error
// estimate |y5 - y4| is at most tolerance * (mean edge length). A step that
// leaves the face is shortened so that it ends on the face's edge (the exit
// point is snapped exactly onto the edge), and the trace continues in the
// adjacent face at the same point, unfolded through the shared edge (the
// point keeps its position along the edge): on a plane the frames coincide,
// on a curved mesh this is the isometric unfolding of the two faces.
//
// A trace stops at
//   Singularity  it enters the face of a singularity that attracts in the
//                tracing direction (forward: sink, attracting focus, center,
//                degenerate; backward: source, repelling focus, center,
//                degenerate), or comes within capture_radius of any other
//                singularity (a saddle); the singularity's position becomes
//                the last point;
//   Boundary     it leaves the mesh through a boundary edge (last point on
//                the edge);
//   Loop         it crosses the same edge in the same direction within
//                loop_tolerance of its previous crossing there and, when it
//                is still spiralling in, the extrapolated distance to the
//                cycle is below loop_closure (a closed orbit);
//   MaxLength    its arc length exceeds max_length (or max_steps steps);
//   Stalled      |V| drops below stall_speed, the step size falls below
//                min_step, or it cannot leave a point.
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/field/vector_field.hpp"

namespace vfd {

struct TraceOptions {
  /// RK45 local error bound per step, in mean edge lengths.
  double tolerance = 1e-5;
  /// Initial step, in mean edge lengths.
  double initial_step = 0.1;
  /// Largest step, in mean edge lengths.
  double max_step = 0.5;
  /// Smallest step, in mean edge lengths: below it the trace stalls.
  double min_step = 1e-9;
  /// Arc-length limit in mesh units; 0 = 4 x the bounding-box diagonal.
  double max_length = 0.0;
  /// Step limit (accepted and rejected).
  int max_steps = 200000;
  /// |V| at or below stall_speed * (largest vertex |V|) stalls the trace. The
  /// default 0 stalls only on an exact zero: the unit direction field is
  /// traced however weak the field (far from all elements it is ~e^-300).
  double stall_speed = 0.0;
  /// Edge re-crossings closer than this (mean edge lengths) close a loop...
  double loop_tolerance = 1e-3;
  /// ... once the spiral's remaining distance to its cycle, extrapolated from
  /// the shrinking re-crossing gaps, is below this (mean edge lengths).
  double loop_closure = 1e-2;
  /// Distance (mean edge lengths) at which a trace is captured by a
  /// singularity it does not end at by entering its face (saddles).
  double capture_radius = 0.05;
  /// A step that leaves its face is shortened (secant on its length)
  /// until it ends within this distance (mean edge lengths) of the edge,
  /// before or beyond it; the end is then put on the edge. A tenth of the
  /// step tolerance: the position moves by at most that. 0: the earlier rule
  /// (shorten to the chord's fraction, accept the steps that stop short, until
  /// the step starts within 1e-9 of the edge), which takes about twice the
  /// field evaluations per edge crossed; kept to compare against.
  double edge_landing = 1e-6;
};

/// A traced trajectory.
struct Trajectory {
  std::vector<Vec3> points;
  std::vector<int> faces;
  Separatrix::End end = Separatrix::End::MaxLength;
  int end_singularity = -1;
  double length = 0.0;
  /// Largest accepted RK45 error estimate (mesh units) and step counts.
  double max_error = 0.0;
  int accepted_steps = 0;
  int rejected_steps = 0;
};

/// Traces trajectories of one field; singularities are the stopping targets.
class StreamlineTracer {
 public:
  StreamlineTracer(const VectorField& field, const std::vector<Singularity>& singularities,
                   const TraceOptions& options = {});

  /// Traces from face-local position x of face f, forward (along V) or
  /// backward. The singularity at position `ignore` of the list (e.g. the
  /// saddle a separatrix leaves) is not a target until the trace is 2 capture
  /// radii away from it. end_singularity is the target's Singularity::id.
  Trajectory trace(int f, const Vec2& x, bool forward, int ignore = -1) const;

  /// Moves from (f, x) along the straight face-local displacement d, crossing
  /// edges by unfolding. Returns false when it leaves the mesh.
  bool moveStraight(int& f, Vec2& x, const Vec2& d) const;

  /// Absolute RK45 tolerance (mesh units).
  double absoluteTolerance() const { return tol_; }

 private:
  Vec2 direction(int f, const Vec2& x, double sign, bool& ok) const;
  Vec3 world(int f, const Vec2& x) const;

  const VectorField& field_;
  const std::vector<Singularity>& sings_;
  TraceOptions opt_;
  double edge_ = 1.0, tol_ = 1e-5, landing_ = 1e-6, max_length_ = 0.0, stall_ = 0.0;
  std::vector<std::pair<int, int>> face_sing_;  // sorted (face, singularity id)
  std::vector<int> face_first_sing_;            // per face: its first entry of face_sing_, or -1
};

struct SeparatrixOptions {
  TraceOptions trace;
  /// Seed distance from the saddle along its eigen-directions, in mean edge
  /// lengths.
  double seed_offset = 1e-2;
  /// Worker threads (0 = all hardware threads).
  int threads = 0;
};

/// The four separatrices of every saddle: outgoing ones (+/- outgoing
/// direction) traced forward, incoming ones traced backward. Each polyline
/// starts at the saddle. Order: per saddle, outgoing +, outgoing -, incoming
/// +, incoming -.
std::vector<Separatrix> traceSeparatrices(const VectorField& field,
                                          const std::vector<Singularity>& singularities,
                                          const SeparatrixOptions& options = {});

}  // namespace vfd
