#pragma once
// Small helpers for moving tangent vectors between a vertex's tangent space
// (its frame, angles normalized as in Eq. 10) and the frame of one of its
// faces, and for rotating local 2D vectors.
#include <cmath>
#include <vector>

#include "vfd/core/mesh.hpp"

namespace vfd {

/// Rotation (radians) that Eq. 10 applies to a vector of the vertex at corner
/// c of face f to express it in f's frame along the ray at Euclidean angle
/// beta from the corner's first edge (VectorField::transportedVector).
double cornerRotation(const Mesh& mesh, int f, int c, double beta);

/// Inverse of Eq. 10's corner transport: a face-frame vector w at the ray
/// beta from corner c of face f, expressed in that vertex's frame.
Vec2 faceToVertexFrame(const Mesh& mesh, int f, int c, const Vec2& w, double beta);

/// Gradient (face frame, constant in the face) of the linear interpolation of
/// per-vertex values g on face f.
Vec2 faceGradient(const Mesh& mesh, int f, double g0, double g1, double g2);

/// Gradient of the linear interpolation of per-vertex values g at vertex v,
/// in v's frame: the corner-angle weighted mean of the fan's face gradients,
/// each moved into the vertex frame along its corner's bisector (second order
/// on a flat fan). Faces with a non-finite value are skipped.
Vec2 vertexGradient(const Mesh& mesh, const std::vector<double>& g, int v);

/// vertexGradient for many fields on one mesh: the rotations that carry each
/// corner's face gradient into its vertex frame along the corner's bisector
/// are computed once (they do not depend on the field).
class VertexGradients {
 public:
  explicit VertexGradients(const Mesh& mesh);

  /// Per face, the gradient of g (faceGradient), zero where one of the face's
  /// values is not finite; faces split over `threads` workers (0: all).
  std::vector<Vec2> faceGradients(const std::vector<double>& g, int threads = 0) const;

  /// vertexGradient(mesh, g, v) from faceGradients(g): the same value.
  Vec2 at(const std::vector<Vec2>& face_gradients, int v) const;

 private:
  const Mesh* mesh_;
  // Per corner h = 3f + c: cos and sin of the rotation into the vertex frame.
  std::vector<Vec2> rotation_;
};

/// Angle wrapped to (-pi, pi].
double wrapToPi(double a);

/// v rotated counter-clockwise by angle (radians).
inline Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace vfd
