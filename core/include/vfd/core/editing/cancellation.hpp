#pragma once
// Singularity pair cancellation (paper §5.3.1) of a saddle and any index +1
// singularity (source, sink, center, focus).
//
// The field is first rotated so that the +1 singularity becomes a source
// (sourceRotationAngle: zero curl, largest divergence; a sink turns by pi, a
// center by a quarter turn, Fig. 10), a few neighbouring angles are tried
// when that one fails. In the rotated field W:
//   M      = the source's triangle, Omega(M) its forward image;
//   S1, S2 = the saddle's outgoing separatrices;
//   N      = the faces covering S1 and S2 up to gamma of their length;
//   R      = the component of Omega(M) ∩ Omega^-1(N) holding both, with a
//            capsule of faces around the pair added (so that the pair lies
//            inside R rather than on its boundary, where the source and the
//            saddle sit in the exact intersection) and holes filled;
// R must be simply connected, hold no other singularity and have the trivial
// Conley index (line 9); then the interior of R is smoothed (Eq. 7) and the
// result kept only when R is free of singularities, otherwise undone (lines
// 12-15). gamma follows the paper's binary search. When no gamma gives such
// an R but the connecting orbit exists, disks about the pair and then tubes
// of faces about the traced orbit are checked and smoothed the same way. The kept values are
// rotated back (the compensating rotation) into the interior vertices of R
// only: every other vertex value stays bit-for-bit the same, so every other
// singularity keeps its face, position and type.
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/editing/topological_edit_result.hpp"

namespace vfd {

struct CancelOptions {
  /// The gamma search stops when its step is at most this (paper's delta).
  double delta = 1.0 / 32.0;
  /// Fill holes of R that hold no singularity before checking it (a hole
  /// makes R not simply connected; filling it keeps the checks honest since
  /// the filled faces are checked like the rest).
  bool fill_holes = true;
  /// Radii, relative to the distance between the pair, of the capsules of
  /// faces added to R around the pair (disks about s+, the midpoint and s-),
  /// tried in order, each with its own gamma search. 0.5 first: it keeps the
  /// pair well inside R (with c = 0, the paper's bare intersection, the pair
  /// often sits on R's boundary and the old source still shows as a corner
  /// of radiating flow) at half the region of 0.8, which is the fallback.
  std::vector<double> capsule_radii{0.5, 0.8, 0.0};
  /// The saddle's outgoing separatrices (N) are traced at most this long
  /// (mesh units); 0 = a quarter of the bounding-box diagonal or 4 times the
  /// distance between the pair, whichever is shorter (longer ones only make R
  /// larger and slower). The connecting orbit is not held to it: it is traced
  /// to its end (trace.max_length, 0 = 4 diagonals), since an orbit that
  /// spirals out of a focus is much longer than the distance between the pair.
  double max_separatrix_length = 0.0;
  /// Radii, relative to the distance between the pair (at least 2 mean edge
  /// lengths), of the tubes of faces about the traced connecting orbit, tried
  /// in order when the flow regions and the disks about the pair fail: a
  /// curved orbit leaves those disks (they are centred on the straight
  /// segment), while a tube holds it wherever it runs. (0.05 to 0.5: on the
  /// surface test's random designs 3 radii cancel 102 of 114 connected
  /// pairs, these 6 103.)
  std::vector<double> tube_radii{0.05, 0.1, 0.15, 0.2, 0.3, 0.5};
  /// Region growing stays within this distance of the pair's midpoint,
  /// relative to the distance between the pair (at least 8 edges); 0 = no
  /// limit. Growth across exit edges leaks over separatrices, where the flow
  /// runs along the edges, and would otherwise flood much of the domain; the
  /// Conley check still decides whether the bounded region is a block.
  /// (1.0 keeps the 300-random-design success rate of 1.5 at less than half
  /// the region.)
  double max_region_radius = 1.0;
  /// Rotations tried besides the source-making one: this many on each side,
  /// pi/8 apart (each keeps the +1 singularity repelling).
  int extra_rotations = 2;
  /// Automatic partner choice: how many of the nearest candidates are tried.
  int max_partners = 6;
  /// Classification of singularities in the rotated fields.
  SingularityOptions singularities;
  /// Separatrix tracing.
  TraceOptions trace;
};

/// Cancels singularities a and b (indices into `singularities`, which must
/// be findSingularities(field) or a list with the same faces): one a saddle
/// (index -1), the other of index +1. A failed cancellation returns ok =
/// false, the field unchanged and the reason (wrong pair, no connecting
/// orbit, region not simply connected, other singularities, Conley index not
/// trivial, smoothing left a singularity). Throws InvalidInputError when a or
/// b is out of range.
TopologicalEditResult cancelPair(const VectorField& field,
                                 const std::vector<Singularity>& singularities, int a, int b,
                                 const CancelOptions& options = {});

/// Cancels singularity a with the partner of opposite index that gives the
/// smallest valid region among the max_partners nearest candidates (paper §8
/// future work); TopologicalEditResult::partner names it. Throws InvalidInputError when
/// a is out of range.
TopologicalEditResult cancelWithPartner(const VectorField& field,
                                        const std::vector<Singularity>& singularities, int a,
                                        const CancelOptions& options = {});

/// Whether, after the rotation that turns the +1 singularity into a source,
/// one of the saddle's incoming separatrices traced backward (up to
/// options.trace.max_length) ends at it without leaving the faces the
/// regions about the pair may use (within max_region_radius of the pair's
/// midpoint, no other singularity's face): the connecting orbit that pair
/// cancellation relies on.
bool hasConnectingOrbit(const VectorField& field, const std::vector<Singularity>& singularities,
                        int plus, int saddle, const CancelOptions& options = {});

/// Index of the singularity nearest to a position (document coordinates on a
/// plane, 3D on a mesh), or -1 for an empty list.
int nearestSingularity(const std::vector<Singularity>& singularities, const Vec3& position);

}  // namespace vfd
