#pragma once
// Zero of the field inside a face whose interpolation (Eq. 10) is not linear:
// a face with a non-Euclidean vertex on a curved mesh. The paper (§6.2.2)
// locates it by a binary search along the edge opposite the non-Euclidean
// vertex; this first implementation runs a damped Newton iteration on
// VectorField::evaluateLocal with a finite-difference Jacobian, restarted from
// several points of the face, and keeps the point of least |V| clamped into
// the face. The surface module replaces the implementation (same contract).
#include "vfd/core/vector_field.hpp"

namespace vfd {

struct NonlinearZeroOptions {
  /// Stop when |V| <= tolerance * (largest corner value magnitude).
  double tolerance = 1e-12;
  /// Newton iterations per start point.
  int max_iterations = 60;
};

/// Face-local position (relative to corner 0, as Mesh::cornerLocal) of the
/// zero of the field in face f, inside or on the boundary of the face. Meant
/// for faces with a non-zero Poincaré index; for others it returns the point
/// of least |V| it found.
Vec2 locateSingularityNonlinear(const VectorField& field, int f,
                                const NonlinearZeroOptions& options = {});

/// Closest point of face f (face-local coordinates) to x.
Vec2 clampToFace(const Mesh& mesh, int f, const Vec2& x);

}  // namespace vfd
