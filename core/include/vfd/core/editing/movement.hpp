#pragma once
// Singularity movement (paper §5.3.2) of any linear singularity to a target
// point of a planar domain or of a curved mesh.
//
// The field is first transformed so that the singularity becomes a source:
// a saddle is mirrored (index -1 -> +1, Fig. 12), then the rotation that
// makes the Jacobian curl-free and diverging is applied (a center turns by a
// quarter turn, a sink by a half turn); neighbouring angles are tried when
// that one fails. On the plane the mirror is across e1 everywhere. On a
// curved mesh only rotations act globally (each value turns in its own
// tangent plane, §6.3); a saddle is mirrored in a disk D about it and the
// target only, across an axis parallel-transported from D's centre (the
// construction of reflectField), and the whole movement is kept inside D.
// In the transformed field W:
//   M  = two rings of faces about the singularity, Omega(M) its forward
//        image, which must contain the target's triangle T (a connecting
//        orbit exists);
//   s' = the point a few edges down the trajectory of W from the target;
//   J  = the trajectory of s' under R_{pi/2} W (across the flow), both ways;
//   N  = the faces covering J up to gamma of its length;
//   R  = the component of Omega(M) ∩ Omega^-1(N) holding M, with T's ring and
//        a capsule about the singularity and the target added (so both lie
//        well inside R) and holes filled.
// R must be simply connected, hold no other singularity and have the Conley
// index of a source (Fig. 4b). T's vertices then get a linear field whose
// zero is the target (the singularity's own Jacobian, transformed, when it
// leaves T on every edge, else an isotropic source, on a curved mesh then a
// mildly anisotropic one, whose node survives Eq. 10's extra turn at
// non-Euclidean vertices; defined in T's face frame and carried into the
// vertex frames by the corner transports of Eq. 10), and
// L = R \ T, entered on its inner and left on its outer boundary (Fig. 4e),
// is smoothed (when the vector Laplacian leaves a pair, the boundary angles
// are extended about the target instead: RegionSmoother::smoothPolar on the
// plane, polarExtension on a curved mesh). The result is kept when R's only
// singularity is the new one in T; gamma follows the same binary search as pair cancellation. The
// kept values are transformed back into the changed vertices only (the interior vertices of R \ T
// and T's vertices, whose incident faces all lie in R), so every singularity outside R keeps its
// face and position exactly and the moved one keeps its index and type.
//
// The linear field forced on T is the singularity's own Jacobian first (so it
// arrives as what it was), then Jacobians on a path of the same linear type
// (a node's eigenvectors turned towards orthogonal and its eigenvalue ratio
// towards 0.95 in log space, a focus's |Im|/|Re| towards 0.02),
// then the isotropic blends above. A node and a focus of one stability have
// the same Conley index (§5.3), so unless MoveOptions::keep_type is set the
// move is also accepted when the singularity arrives as the other sub-type
// of its Conley class (TopologicalEditResult::arrived_as says which); it is
// refused only when no isolating block with the Conley index of a source is
// found or smoothing cannot leave T as R's only singular face.
//
// Guarantee of a successful move: R's only face with a non-zero Poincaré
// index is T, with the singularity's index, and the singularity there has
// the original type, or (keep_type = false, a source, sink or focus) the
// other type of its Conley class, reported in arrived_as. Its position is the target (snapped, and
// pulled inside T by at most target_margin); on a face with a non-Euclidean vertex the zero is
// placed there by a fixed-point correction (at most 8 steps; the tests find it within 1e-9 mean
// edge lengths of the target).
#include <vector>

#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/editing/topological_edit_result.hpp"

namespace vfd {

struct MoveOptions {
  /// The gamma search stops when its step is at most this.
  double delta = 1.0 / 32.0;
  /// Fill holes of R that hold no singularity.
  bool fill_holes = true;
  /// Distance of s' down the flow from the target, in mean edge lengths.
  double lead_distance = 3.0;
  /// Each half of J is traced at most this long (mesh units); 0 = a quarter
  /// of the bounding-box diagonal or twice the distance from the singularity
  /// to the target, whichever is shorter.
  double max_transverse_length = 0.0;
  /// Radii, relative to the distance from the singularity to the target, of
  /// the capsule of faces (disks about the singularity, the midpoint and the
  /// target) added to R, tried in order.
  std::vector<double> capsule_radii{0.8, 0.5, 0.25, 0.0};
  /// Region growing stays within this distance of the midpoint of the
  /// singularity and the target, relative to their distance (at least 8
  /// edges); 0 = no limit (see CancelOptions::max_region_radius), except for
  /// a saddle on a curved mesh, whose reflection disk needs a bound (1.5 is
  /// used then).
  double max_region_radius = 1.5;
  /// The singularity is placed at least this far inside the target's
  /// triangle, in barycentric coordinates (the target is pulled towards the
  /// centroid by at most this share of the triangle when it lies on or near an
  /// edge or a vertex).
  double target_margin = 0.05;
  /// Rotations tried besides the source-making one: this many on each side,
  /// pi/8 apart.
  int extra_rotations = 2;
  /// Accept only the exact original type (node stays node, focus stays
  /// focus); false accepts any type of the same Conley class (a source may
  /// arrive as a repelling focus, a sink as an attracting focus, and back).
  bool keep_type = false;
  /// Classification of singularities.
  SingularityOptions singularities;
  /// Trajectory tracing.
  TraceOptions trace;
};

/// Moves singularity `which` (an index into `singularities`, which must be
/// findSingularities(field) or a list with the same faces) to `target`
/// (document coordinates of a plane/image domain; on a mesh a 3D point,
/// snapped to the nearest surface point). A failed movement returns
/// ok = false, the field unchanged and the reason (target not finite,
/// outside the domain or on its boundary, not an index +-1 singularity, no
/// connecting orbit, no isolating block with the index of a source, a saddle
/// on a curved mesh without a simply connected disk to reflect in, smoothing
/// left another singularity). Throws InvalidInputError when `which` is out
/// of range, SolverError when a factorisation fails.
TopologicalEditResult moveSingularity(const VectorField& field,
                                      const std::vector<Singularity>& singularities, int which,
                                      const Vec3& target, const MoveOptions& options = {});

}  // namespace vfd
