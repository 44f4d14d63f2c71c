#pragma once
// Locating and classifying singularities (paper §2, §4.2).
//
// Every face with a non-zero Poincaré index (poincareIndices' convention, so a
// zero on an edge or a vertex belongs to exactly one face) yields one
// singularity: on a linear face at the zero -M^-1 b of its affine form, on a
// face with a non-Euclidean vertex at the zero found by
// locateSingularityNonlinear; the point is clamped into the face. Its type
// comes from the eigenvalues of the Jacobian J there (in the face frame,
// right-handed about the normal):
//   degenerate  sigma_min(J) <= degenerate_tolerance * sigma_max(J) (or J = 0);
//   real eigenvalues (|Im| <= node_tolerance * |lambda|): both > 0 source,
//   both < 0 sink, opposite signs saddle;
//   complex: |Re| <= center_tolerance * |lambda| center (ccw when J(1,0) >
//   J(0,1), i.e. positive curl, else cw), otherwise repelling focus (Re > 0)
//   or attracting focus (Re < 0).
// A singularity at (within vertex_tolerance, barycentrically, of) a vertex
// with non-zero angle defect has a neighbourhood spanning that vertex's whole
// 1-ring: its Jacobian is vertexJacobian (fitted in the vertex's tangent plane
// over the 1-ring, §6.2.1), rotated into the reporting face's frame along the
// corner's first edge, so every incident face gives the same type.
// The default center tolerance 2e-2 accepts a spiral whose radius changes by
// less than ~13 % per turn as a center. Sampling a designed center (whose
// analytic field is divergence-free) on triangles of edge h leaves a
// discretisation error of about |Re| / |lambda| = 0.45 h^2 d for decay d
// (measured): 0.7e-2 for h = 4 px and the document example d = 1e-3, so
// lone centers up to d ~ 0.04 / h^2 are reported as centers.
#include <array>
#include <complex>
#include <span>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/field/vector_field.hpp"

namespace vfd {

struct SingularityOptions {
  /// Relative tolerance sigma_min / sigma_max of J below which a singularity
  /// is degenerate.
  double degenerate_tolerance = 1e-9;
  /// Relative tolerance |Im lambda| / |lambda| below which eigenvalues count
  /// as real (a node, not a focus): rounding makes a double eigenvalue complex.
  double node_tolerance = 1e-9;
  /// Relative tolerance |Re lambda| / |lambda| below which complex
  /// eigenvalues make a center rather than a focus.
  double center_tolerance = 2e-2;
  /// A singularity whose barycentric coordinate of a non-Euclidean vertex is
  /// at least 1 - vertex_tolerance sits at that vertex (see above).
  double vertex_tolerance = 1e-8;
  /// Worker threads for the per-face index pass (0 = all hardware threads).
  int threads = 0;
};

/// Classification of a Jacobian (see the header comment).
SingularityType classifyJacobian(const Mat2& jacobian, const SingularityOptions& options = {});

/// Eigenvalues of a real 2x2 matrix, sorted by decreasing real part, then
/// decreasing imaginary part.
std::array<std::complex<double>, 2> eigenvalues2(const Mat2& m);

/// Unit eigenvector of a real 2x2 matrix for a real eigenvalue.
Vec2 eigenvector2(const Mat2& m, double lambda);

/// Fills type, jacobian, eigenvalues and (saddles) the incoming/outgoing
/// directions of a singularity at face-local x of face f.
Singularity makeSingularity(const VectorField& field, int f, const Vec2& x, int index,
                            const SingularityOptions& options = {});

/// Zero of face f's field, clamped into the face (face-local coordinates).
/// Linear faces: -M^-1 b (the least-squares point nearest the centroid when M
/// is singular); otherwise locateSingularityNonlinear.
Vec2 faceZero(const VectorField& field, int f);

/// Per-face Poincaré indices, identical to poincareIndices(field) but
/// multithreaded and skipping faces whose three corner values lie strictly in
/// an open half-plane (index 0 by construction).
PoincareIndexResult fastPoincareIndices(const VectorField& field, int threads = 0);

/// All singularities, ids 0..n-1 in face order.
std::vector<Singularity> findSingularities(const VectorField& field,
                                           const SingularityOptions& options = {});

/// The vertices whose values differ bit for bit between two fields on the
/// same mesh, ascending. Throws InvalidInputError when the sizes differ.
std::vector<int> changedVertices(const VectorField& before, const VectorField& after);

/// findSingularities(field, options), given `previous` = findSingularities of
/// a field (same mesh, same options) that differs from `field` only at
/// changed_vertices: only the faces whose singularity can depend on those
/// values (the faces around each changed vertex and around its neighbours,
/// for vertexJacobian's 1-ring) are evaluated again; the result equals the
/// full search exactly (ids renumbered in face order). Costs O(changed
/// region + singularities) besides a zeroed per-vertex mark array.
std::vector<Singularity> updateSingularities(const VectorField& field,
                                             const std::vector<Singularity>& previous,
                                             std::span<const int> changed_vertices,
                                             const SingularityOptions& options = {});

}  // namespace vfd
