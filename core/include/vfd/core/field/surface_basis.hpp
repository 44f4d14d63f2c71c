#pragma once
// Surface basis vector fields (paper §6.1): W(p) = f_dp V(alpha_d(p)), the
// planar element field of Eq. 3/4 evaluated at the geodesic polar
// coordinates of p and parallel transported from the element to p.
#include <memory>
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/utilities/progress.hpp"

namespace vfd {

/// A design element placed on a mesh, in the tangent frame of its point (the
/// face frame of at.face: right-handed about the outward normal, so the
/// paper's matrices, e.g. ccw center [[0, -k], [k, 0]], hold as-is).
struct SurfaceElement {
  SurfacePoint at;
  /// Regular element (Eq. 4) when true, singular (Eq. 3) otherwise.
  bool regular = false;
  /// Singular elements: the 2x2 element matrix.
  Mat2 matrix = Mat2::Identity();
  /// Regular elements: V0 in the center frame.
  Vec2 vector = Vec2::Zero();
  /// Decay d of exp(-d rho^2) (mesh units^-2, >= 0).
  double decay = 0.0;
};

/// Basis field of one element at every vertex, in the vertex frames: singular
/// exp(-d rho^2) M (rho cos theta, rho sin theta), regular exp(-d rho^2) V0,
/// then rotated by the polar map's transport. Zero where rho is infinite.
/// Vertices are split over `threads` workers (0: all hardware threads).
/// Throws InvalidInputError for a negative decay.
std::vector<Vec2> surfaceBasisField(const PolarMap& map, const SurfaceElement& element,
                                    int threads = 0);

/// Sum of the elements' basis fields (one polar map each). Where the largest
/// weight at a vertex is below exp(-kMaxDecayExponent) the sum is formed
/// relative to it and held at exp(-kMaxDecayExponent) times that (as
/// evaluateBasisFields on planes), so no vertex loses its direction to
/// underflow; elsewhere it is exactly the element-order sum of
/// surfaceBasisField. An empty list gives the zero field. progress (optional) is called after each
/// element. Throws InvalidInputError for an element outside the mesh or a negative decay.
VectorField surfaceDesignField(const PolarMapper& mapper,
                               const std::vector<SurfaceElement>& elements,
                               const ProgressFn& progress = {});

/// The same sum with the elements' polar maps given (maps[i] about
/// elements[i].at, e.g. kept from an earlier build on the same mesh with the
/// same polar map options): bit for bit surfaceDesignField's field, without
/// computing the maps. Vertices are split over `threads` workers (0: all
/// hardware threads). Throws InvalidInputError when the sizes differ, a map
/// is null or not of the mesh's size, or for a negative decay.
VectorField surfaceDesignField(std::shared_ptr<const Mesh> mesh,
                               const std::vector<const PolarMap*>& maps,
                               const std::vector<SurfaceElement>& elements, int threads = 0);

/// Nearest point of the mesh surface to a 3D point (exact closest point over
/// all faces). Throws InvalidInputError for an empty mesh or a non-finite point.
SurfacePoint closestSurfacePoint(const Mesh& mesh, const Vec3& x);

/// A 3D vector projected onto the tangent plane of face f, in f's frame.
Vec2 projectToFace(const Mesh& mesh, int f, const Vec3& v);

}  // namespace vfd
