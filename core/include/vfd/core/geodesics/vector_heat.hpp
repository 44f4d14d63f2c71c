#pragma once
// The vector heat method (Sharp, Soliman, Crane 2019): parallel transport from
// a point by diffusing a vector with the connection Laplacian, whose edge
// rotations come from the mesh's normalized half-edge angles (the same
// discrete connection as Eq. 10), then normalising. The log map's radius is
// the heat-method distance; its angle is the direction in which the geodesic
// arrives (grad of the distance) measured against the transported center
// frame, which parallel transport along that geodesic preserves (Definition
// 6.1). (Sharp et al. diffuse a radial field instead; seeding it on the
// uneven 1-ring of a point biased the angle by ~0.08 rad on an icosphere,
// the gradient by ~0.005.) The complex system M + t L_conn and the scalar
// heat systems are factorised once and reused; a log map solves the vector
// system and the scalar ones concurrently.
#include <Eigen/SparseCore>
#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/mesh/gradients.hpp"
#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

struct VectorHeatOptions {
  /// Diffusion time t = time_factor * h^2 (h the mean edge length).
  double time_factor = 1.0;
  /// Worker threads for the per-vertex work (0 = all hardware threads); the
  /// result does not depend on it.
  int threads = 0;
};

/// Log map and transport of one center point, per vertex.
struct LogMapResult {
  /// Geodesic distance (heat method), mesh units.
  std::vector<double> radius;
  /// Polar angle of the geodesic leaving the center towards the vertex,
  /// radians, counter-clockwise from the center frame's e1.
  std::vector<double> angle;
  /// Parallel transport as a rotation: a vector at angle phi in the center
  /// frame arrives at vertex v at angle phi + transport[v] in v's frame.
  std::vector<double> transport;
};

/// Connection Laplacian (Hermitian positive semi-definite, n x n complex):
/// row i is sum_j w_ij (X_i - r_ji X_j) with cotangent weights w_ij and r_ji
/// the rotation from vertex j's tangent space to i's along the edge.
Eigen::SparseMatrix<std::complex<double>> connectionLaplacian(const Mesh& mesh);

class VectorHeat {
 public:
  /// Factorises. Throws InvalidInputError for a null/empty mesh and
  /// SolverError when a factorisation fails.
  explicit VectorHeat(std::shared_ptr<const Mesh> mesh, const VectorHeatOptions& options = {});

  const Mesh& mesh() const { return *mesh_; }

  /// Parallel transport of the center frame to every vertex (rotation angles,
  /// LogMapResult::transport convention). Throws InvalidInputError for a
  /// face out of range.
  std::vector<double> transport(const SurfacePoint& center) const;

  /// Log map (radius, angle) and transport; the center frame is the face
  /// frame of center.face.
  LogMapResult logMap(const SurfacePoint& center) const;

  const HeatGeodesics& scalar() const { return scalar_; }
  /// Vertex gradients on this mesh (shared with callers that need them).
  const VertexGradients& gradients() const { return *gradients_; }

 private:
  Eigen::VectorXcd diffuseVector(const Eigen::VectorXcd& rhs) const;
  // The complex system's set-up, done by scalar_'s constructor beside its
  // own (geodesic_heat.hpp): it fills vector_ and gradients_, hence their
  // place before scalar_.
  HeatGeodesics::Companion companion();

  std::shared_ptr<const Mesh> mesh_;
  int threads_ = 0;
  std::shared_ptr<const SparseCholesky<std::complex<double>>> vector_;
  std::optional<VertexGradients> gradients_;
  HeatGeodesics scalar_;
};

}  // namespace vfd
