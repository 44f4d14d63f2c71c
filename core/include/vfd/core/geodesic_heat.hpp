#pragma once
// Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013):
// diffuse heat from the source for a short time t, normalise its gradient,
// and recover the distance whose gradient best matches it by a Poisson solve.
// Both sparse systems (M + tL and L) are factorised once in the constructor
// (Eigen SimplicialLDLT) and reused for every source.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "vfd/core/mesh.hpp"

namespace vfd {

struct HeatGeodesicOptions {
  /// Diffusion time t = time_factor * h^2, h the mean edge length (the paper's
  /// recommendation is 1).
  double time_factor = 1.0;
};

/// Cotangent Laplacian (positive semi-definite: L_ii = sum of the off-diagonal
/// weights' magnitudes) of a mesh, n x n.
Eigen::SparseMatrix<double> cotanLaplacian(const Mesh& mesh);

/// Half the cotangent of the interior angle at corner c of face f: the
/// weight this face gives the opposite edge in the cotangent Laplacian.
double halfCotangent(const Mesh& mesh, int f, int c);

/// Lumped (barycentric) vertex areas, one third of each incident face.
Eigen::VectorXd vertexAreas(const Mesh& mesh);

class HeatGeodesics {
 public:
  /// Builds and factorises the two systems. Throws InvalidInputError for a
  /// null or empty mesh and SolverError when a factorisation fails.
  explicit HeatGeodesics(std::shared_ptr<const Mesh> mesh, const HeatGeodesicOptions& options = {});

  const Mesh& mesh() const { return *mesh_; }
  /// Diffusion time used (mesh units squared).
  double time() const { return t_; }

  /// Approximate geodesic distance from a surface point to every vertex
  /// (mesh units); shifted so that the source face's vertices match their
  /// straight-line distance on average. Vertices in other components get
  /// infinity. Throws InvalidInputError when the point's face is out of range.
  std::vector<double> distance(const SurfacePoint& source) const;

  /// Solves (M + tL) u = rhs with the stored factorisation.
  Eigen::VectorXd diffuse(const Eigen::VectorXd& rhs) const;

  /// Mass (lumped areas).
  const Eigen::VectorXd& mass() const { return mass_; }

 private:
  std::shared_ptr<const Mesh> mesh_;
  double t_ = 0;
  Eigen::VectorXd mass_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> heat_, poisson_;
  // Per corner h = 3f + c: 0.5 * cot of the interior angle (for divergence).
  std::vector<double> half_cot_;
};

}  // namespace vfd
