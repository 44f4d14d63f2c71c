#pragma once
// Matrix actions on flows (paper §5.1): a 2x2 matrix applied to the vertex
// values, globally or on the vertices of a region. All matrices act in frame
// coordinates, which are right-handed about the normal: on a plane domain
// (normal -z, e1 = +x, e2 = -y) "counter-clockwise" is counter-clockwise on
// screen, on a surface it is counter-clockwise seen from outside.
//
// Rotation keeps the position and the Poincaré index of every singularity in
// the changed area (det R = 1) and satisfies Eq. 6 per face
// (curl^2 + div^2 is invariant); reflection keeps positions and negates the
// indices (det F = -1). On a curved mesh a reflection needs a frame shared by
// the region's vertices: one parallel-transported from the region's center.
#include <vector>

#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

/// The paper's flow reflector F_theta = [[cos, -sin], [-sin, -cos]]. It
/// mirrors across the line at angle -theta/2 (F_0 = diag(1, -1) mirrors across
/// the x-axis); see docs/design.md §4.
Mat2 paperReflectionMatrix(double theta);

/// Mirror across the line through the origin at angle `axis` (radians,
/// counter-clockwise from e1): F_{-2 axis}. This is what the design
/// document's `reflect.axis` means.
Mat2 mirrorMatrix(double axis);

/// The field with every listed vertex value replaced by M * value; every other
/// value is copied unchanged. On a non-planar mesh only matrices that commute
/// with rotations (a R_theta, a > 0) are frame independent; mirrors need a
/// planar mesh. Throws InvalidInputError when a vertex id is out of range or
/// when M is not a scaled rotation and the mesh is not planar.
VectorField applyMatrix(const VectorField& field, const Mat2& M, const std::vector<int>& vertices);

/// applyMatrix on every vertex.
VectorField applyMatrix(const VectorField& field, const Mat2& M);

/// Flow rotation by theta on the vertices of the region's faces (pass a
/// whole-domain region for a global rotation). Valid on any mesh: each value
/// turns in its own tangent plane (§6.3).
VectorField rotateField(const VectorField& field, double theta, const FaceRegion& region);

/// Mirror across the line at `axis` on the vertices of the region's faces.
/// On a plane the axis is measured from e1 (+x). On a curved mesh vertex
/// frames are not correlated, so the axis is measured in the face frame of
/// the region's center (regionCenter) and parallel-transported from there to
/// every vertex of the region (VectorHeat::transport); the region must then
/// be simply connected (a disk), since a frame transported around a handle or
/// over a whole closed surface does not come back to itself. Values outside
/// the region's vertices are copied bit-for-bit. Throws InvalidInputError for
/// a region on a curved mesh that is not a disk, SolverError when the
/// transport's factorisation fails.
VectorField reflectField(const VectorField& field, double axis, const FaceRegion& region);

/// The region's face nearest to its area-weighted mean centroid, as a
/// surface point at that face's centroid (the origin of the frame that
/// region-local operations on a curved mesh transport). Throws
/// InvalidInputError for an empty region.
SurfacePoint regionCenter(const Mesh& mesh, const FaceRegion& region);

/// Rotation angle theta for which R_theta J has zero curl and positive
/// divergence: the most source-like rotation of a singularity with Jacobian J
/// (atan2(-curl, div); pi for a pure sink). For an index +1 singularity R_theta
/// J is then a source (a node or a star with real positive eigenvalues).
double sourceRotationAngle(const Mat2& J);

}  // namespace vfd
