#pragma once
// The "smoothest" design method (issue #14): the smoothest unit tangent field
// whose singularities are exactly the designed ones plus those the Euler
// characteristic forces, shaped like each element's own basis field near it.
//
//   1. Singularity set: each singular element's index (sign of det M: +1 for
//      sources, sinks and centers, -1 for saddles) at the vertex of its face
//      nearest the element point; on each closed component, |chi - sum k|
//      forced singularities of sign chi - sum k placed farthest-point (the
//      vertex of least potential of unit sources at the elements and the
//      ones already placed: the cotan Laplacian's Green's function, one solve
//      with the connection's factor). Boundaries absorb index: none are
//      forced there.
//   2. The trivial connection with those indices (trivial_connection.hpp);
//      a unit field parallel under it, propagated over the faces, averaged to
//      the vertices (Eq. 10's corner transport at the corner's mid ray).
//   3. Phases: one global rotation matches the first element; every further
//      element's phase is imposed by twisting the connection along the dual
//      tree path from the first element's face to its own (one solve each),
//      which keeps every singularity.
//   4. Each element's own basis field (M u with u its local unfolded
//      coordinates, transported) is imposed exactly on the vertices of its
//      face's 1-ring (so its zero, type and Jacobian are the element's) and
//      blended into the propagated field over `support_rings` further rings.
//      A blend whose two fields are pi/2 or more apart at some vertex would
//      risk a zero; such a blend is dropped and reported.
//
// One factorisation per mesh (the designer's TrivialConnectionSolver), reused
// by every design() call.
#include <memory>
#include <vector>

#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/field/trivial_connection.hpp"
#include "vfd/core/field/vector_field.hpp"

namespace vfd {

struct SmoothestOptions {
  /// Rings beyond the hard 1-ring over which an element's field is blended
  /// into the propagated one (>= 0).
  int support_rings = 2;
  /// Worker threads (0 = all hardware threads).
  int threads = 0;
  TrivialConnectionOptions connection;
};

struct SmoothestResult {
  VectorField field;
  /// Per element: its point (3D), for the next design() of a drag.
  std::vector<Vec3> element_points;
  /// Per element: the vertex that carries its index (-1 for regular elements
  /// and for elements whose face has only boundary vertices).
  std::vector<int> element_vertices;
  /// Vertices of the forced singularities and their indices (+1 or -1).
  std::vector<int> forced_vertices;
  std::vector<int> forced_indices;
  /// Per element: true when its blend was dropped (fields pi/2 or more apart).
  std::vector<char> blend_dropped;
  /// Largest |u_e| of the connection (radians).
  double max_adjustment = 0.0;
  /// Largest angle between an element's field and the propagated field on
  /// its blend rings, after the phases (radians; 0 without blend rings).
  double max_blend_angle = 0.0;
};

class SmoothestDesigner {
 public:
  /// Factorises the mesh's cotan Laplacian once. Throws as
  /// TrivialConnectionSolver, and InvalidInputError for support_rings < 0.
  explicit SmoothestDesigner(std::shared_ptr<const Mesh> mesh,
                             const SmoothestOptions& options = {});
  ~SmoothestDesigner();
  SmoothestDesigner(const SmoothestDesigner&) = delete;
  SmoothestDesigner& operator=(const SmoothestDesigner&) = delete;

  /// The field of the elements (SurfaceElement: point, matrix or vector; the
  /// decay is ignored, the field is unit away from the elements). Throws
  /// InvalidInputError for an element outside the mesh or a singular element
  /// whose matrix has det 0. An empty list gives the smoothest field with
  /// only the forced singularities.
  ///
  /// previous (optional): the result for the same elements before a change.
  /// When the forced singularities needed are the same and every element
  /// moved less than a quarter of its distance to each of them, they stay
  /// where they were (no placement solve: the interactive drag); otherwise they
  /// are placed anew, exactly as without it.
  SmoothestResult design(const std::vector<SurfaceElement>& elements,
                         const SmoothestResult* previous = nullptr) const;

  const TrivialConnectionSolver& solver() const { return *solver_; }

 private:
  std::shared_ptr<const Mesh> mesh_;
  SmoothestOptions options_;
  std::unique_ptr<TrivialConnectionSolver> solver_;
  std::vector<Vec2> corner_to_vertex_;  // per half-edge (corner): cos, sin
  std::vector<int> tree_parent_, tree_edge_;
  std::vector<double> tree_sign_, tree_levi_civita_;
};

}  // namespace vfd
