#pragma once
// Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013):
// diffuse heat from the source for a short time t, normalise its gradient,
// and recover the distance whose gradient best matches it by a Poisson solve.
// Both sparse systems (M + tL and L) are factorised once in the constructor
// (CHOLMOD with a METIS ordering when built with it, else Eigen's
// SimplicialLLT) and reused for every source.
#include <Eigen/SparseCore>
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

template <class Scalar>
class SparseCholesky;
class LaplacianPattern;

struct HeatGeodesicOptions {
  /// Diffusion time t = time_factor * h^2, h the mean edge length (the paper's
  /// recommendation is 1).
  double time_factor = 1.0;
  /// Worker threads for the solves and the per-face work of a distance
  /// (0 = all hardware threads; at most two are used); the result does not
  /// depend on it.
  int threads = 0;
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

  /// Solves (M + tL) u = rhs with the stored factorisation. Safe to call
  /// from several threads (as distance()).
  Eigen::VectorXd diffuse(const Eigen::VectorXd& rhs) const;

  /// Mass (lumped areas).
  const Eigen::VectorXd& mass() const { return mass_; }

  /// The fill-reducing ordering of both factorisations (a permutation of the
  /// vertices), for factorising another system with the cotangent
  /// Laplacian's pattern without ordering it again (vector_heat.hpp).
  const std::vector<int>& factorOrdering() const;

 private:
  friend class VectorHeat;
  // Set-up work of a solver built on top of this one (VectorHeat's complex
  // system), done by the constructor beside its own: `assemble` beside the
  // fill-reducing ordering (with the Laplacian's pattern and corner weights,
  // the diffusion time and the mass), `factorise` with that ordering beside
  // the two factorisations. Neither runs METIS (which is not safe to run
  // twice at once) nor throws. Empty functions: no companion.
  struct Companion {
    std::function<void(const LaplacianPattern& pattern, const std::vector<double>& half_cotangents,
                       double t, const Eigen::VectorXd& mass)>
        assemble;
    std::function<void(const std::vector<int>* ordering)> factorise;
  };
  HeatGeodesics(std::shared_ptr<const Mesh> mesh, const HeatGeodesicOptions& options,
                Companion companion);
  // The gradient and divergence operators and the components (needs mass_).
  void buildOperators(const std::vector<double>& half_cotangents);

  std::shared_ptr<const Mesh> mesh_;
  int threads_ = 0;
  double t_ = 0;
  Eigen::VectorXd mass_;
  // Factorisations of M + tL and of the (shifted) L; shared by copies.
  std::shared_ptr<const SparseCholesky<double>> heat_, poisson_;
  // Per face: N x (edge opposite corner c), c = 0..2 (grad u of the linear
  // interpolation is their sum weighted by u, up to 1 / 2A).
  std::vector<std::array<Vec3, 3>> grad_ops_;
  // Per corner h = 3f + c: the vector whose dot product with a face vector X
  // is the corner vertex's share of the integrated divergence of X (its two
  // edges weighted by the cotangents opposite them).
  std::vector<Vec3> div_ops_;
  // Component per vertex (-1: isolated) and the area of each component.
  std::vector<int> vertex_component_;
  std::vector<double> component_area_;
};

}  // namespace vfd
