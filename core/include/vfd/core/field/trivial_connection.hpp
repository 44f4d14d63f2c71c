#pragma once
// Trivial connections (Crane, Desbrun, Schröder, "Trivial Connections on
// Discrete Surfaces", SGP 2010): the smallest rotation u_e added to the
// Levi-Civita transport across each dual edge such that the holonomy of the
// adjusted connection is 2 pi k_v around every interior vertex v (k_v the
// prescribed index, sum k = chi on closed components) and a multiple of 2 pi
// around every other dual cycle (the tree-cotree generators of the handles
// and of all but one boundary loop). A unit field parallel under it has
// singularities exactly at the prescribed vertices, and it is the smoothest
// such field: u minimises sum u_e^2 / w_e with cotan weights w_e.
//
// The minimiser is u = W C^T lambda with (C W C^T) lambda = b, where C W C^T
// is the cotan Laplacian on the interior vertices (one vertex pinned per
// closed component): it is factorised once per mesh, and every prescription
// costs one solve. The generators are imposed through a capacitance matrix
// whose columns are computed in the constructor; further dual-path
// constraints (element phases) go through twist(), one solve per path.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

template <class Scalar>
class SparseCholesky;

struct TrivialConnectionOptions {
  /// Cotan weights below this fraction of the mean positive weight (obtuse
  /// pairs, slivers) are raised to it, so that the weighted norm is definite.
  double min_weight = 1e-6;
  /// Worker threads for the solves (0 = all hardware threads).
  int threads = 0;
};

/// Indices prescribed at vertices: (vertex, k). Several entries for one vertex
/// add. Entries at boundary vertices are allowed and have no effect (the
/// boundary absorbs index).
struct IndexPrescription {
  std::vector<std::pair<int, int>> vertex_index;
};

/// A path of dual edges: the half-edges crossed, each from face(h) into the
/// face of its twin, in order.
using DualPath = std::vector<int>;

/// A weighted sum of dual-edge crossings (half-edge, weight): e.g. the mean
/// of several paths, whose transport is the mean of theirs.
using DualChain = std::vector<std::pair<int, double>>;

/// The chain of a path (every crossing with weight 1).
DualChain chainOf(const DualPath& path);

class TrivialConnectionSolver {
 public:
  /// Builds and factorises the cotan Laplacian of mesh and the generator
  /// cycles. Throws InvalidInputError for a null or empty mesh, SolverError
  /// when the factorisation fails.
  explicit TrivialConnectionSolver(std::shared_ptr<const Mesh> mesh,
                                   const TrivialConnectionOptions& options = {});
  ~TrivialConnectionSolver();
  TrivialConnectionSolver(const TrivialConnectionSolver&) = delete;
  TrivialConnectionSolver& operator=(const TrivialConnectionSolver&) = delete;

  const Mesh& mesh() const { return *mesh_; }
  const std::shared_ptr<const Mesh>& meshPtr() const { return mesh_; }

  /// The rotations u (radians, one per edge, applied when crossing from the
  /// face of Mesh::edgeHalfedge(e) into its twin's; 0 on boundary edges) of
  /// the trivial connection with the prescribed indices. Throws
  /// InvalidInputError when the indices at the interior vertices of a closed
  /// component do not sum to its Euler characteristic, or a vertex is out of
  /// range.
  std::vector<double> solve(const IndexPrescription& prescription) const;

  /// The smallest change of u that turns the transport along each path by
  /// the given angle (radians) and keeps every vertex and generator holonomy:
  /// the connection stays trivial with the same singularities. One solve per
  /// path. Throws InvalidInputError when the sizes differ or the paths are
  /// dependent (e.g. two identical paths).
  std::vector<double> twist(std::vector<double> u, const std::vector<DualPath>& paths,
                            const std::vector<double>& angles) const;
  /// The same for chains: the transport along each chain (weighted sum of
  /// its crossings) turns by the given angle.
  std::vector<double> twist(std::vector<double> u, const std::vector<DualChain>& chains,
                            const std::vector<double>& angles) const;

  /// solve(prescription), then twist(u, chains, angles(u)): the same u, bit
  /// for bit, but the prescription's right-hand side and the chains' columns
  /// are solved together, in one pass over the factor (the chains do not
  /// depend on u, only their angles do). angles gets the untwisted u and
  /// returns one angle per chain. Throws as solve() and twist().
  std::vector<double> solveTwisted(
      const IndexPrescription& prescription, const std::vector<DualChain>& chains,
      const std::function<std::vector<double>(const std::vector<double>&)>& angles) const;

  /// The potential of unit sources at the given vertices (several entries
  /// add): the solution of L phi = sum delta_v - mean on each closed
  /// component (phi = 0 at the pinned vertex), with phi = 0 on the boundary
  /// elsewhere. It is largest at the sources and smallest far from all of
  /// them (the Green's function of the cotan Laplacian, one solve with the
  /// factor). Throws InvalidInputError for a vertex out of range.
  std::vector<double> sourcePotential(const std::vector<int>& vertices) const;

  /// Angle by which crossing half-edge h (from face(h) into face(twin(h)))
  /// turns a face-frame vector under the adjusted connection: Levi-Civita
  /// (the shared edge keeps its direction) plus the signed u of its edge.
  double crossing(const std::vector<double>& u, int h) const;
  /// Levi-Civita part of crossing(): 0 for a boundary half-edge.
  double leviCivita(int h) const;
  /// Sum of crossing() along a path.
  double transport(const std::vector<double>& u, const DualPath& path) const;
  double transport(const std::vector<double>& u, const DualChain& chain) const;

  /// The dual spanning forest: faces in breadth-first order, each (except
  /// the roots, one per component) entered by the half-edge treeEntry(f)
  /// of its parent face.
  const std::vector<int>& treeOrder() const { return tree_order_; }
  int treeEntry(int f) const { return tree_entry_[f]; }
  /// The dual path between two faces of one component through the forest.
  DualPath treePath(int from_face, int to_face) const;

  /// Generator cycles (2g + b - 1 per component of genus g with b > 0
  /// boundary loops, 2g when closed).
  const std::vector<DualPath>& generators() const { return generators_; }
  /// Cotan weight (clamped) of each edge.
  const std::vector<double>& weights() const { return weights_; }
  /// Number of factorisations done (1: the constructor's).
  int factorisations() const { return factorisations_; }
  /// Euler characteristic and closedness of each component (faceComponent ids).
  const std::vector<int>& componentEuler() const { return component_euler_; }
  const std::vector<char>& componentClosed() const { return component_closed_; }

 private:
  // Vertex rows of C W G^T for a path, solved: the capacitance column.
  struct PathColumn {
    std::vector<double> z;  // W (G^T - C^T A^-1 C W G^T), per edge
  };
  PathColumn column(const DualChain& chain) const;
  // The column's right-hand side (vertex rows of C W G^T) and, from its
  // solution y, the column itself.
  Eigen::VectorXd columnRhs(const std::vector<std::pair<int, double>>& coef) const;
  PathColumn columnFrom(const std::vector<std::pair<int, double>>& coef,
                        const Eigen::VectorXd* y) const;
  // The chain's coefficient per edge, as (edge, coefficient) sorted by edge
  // with repeated edges summed (zeros dropped).
  std::vector<std::pair<int, double>> rowCoefficients(const DualChain& chain) const;
  // solve()'s right-hand side after checking the prescription, and u from
  // the solution lambda (null: no factor) with the generators imposed.
  Eigen::VectorXd prescriptionRhs(const IndexPrescription& prescription) const;
  std::vector<double> connectionFrom(const Eigen::VectorXd* lambda) const;
  // twist() with the chains' columns given.
  std::vector<double> twistWith(std::vector<double> u, const std::vector<DualChain>& chains,
                                const std::vector<PathColumn>& columns,
                                const std::vector<double>& angles) const;
  std::vector<double> applyConstraints(std::vector<double> u, const std::vector<DualChain>& rows,
                                       const std::vector<const PathColumn*>& columns,
                                       const std::vector<double>& changes) const;

  std::shared_ptr<const Mesh> mesh_;
  int threads_ = 0;
  std::vector<double> weights_;      // per edge
  std::vector<double> levi_civita_;  // per edge, from face(edgeHalfedge) into the twin's
  std::vector<int> unknown_;         // per vertex: row of the system or -1
  int rows_ = 0;
  std::vector<int> vertex_component_;  // per vertex, -1 when isolated
  // Per edge: the rows of its tail and head; kNoRow on boundary edges (no
  // dual edge), -1 for a boundary or pinned vertex.
  static constexpr int kNoRow = -2;
  std::vector<int> edge_tail_unknown_, edge_head_unknown_;
  std::unique_ptr<SparseCholesky<double>> factor_;
  int factorisations_ = 0;
  std::vector<int> tree_order_, tree_entry_, tree_depth_;
  std::vector<DualPath> generators_;
  std::vector<PathColumn> generator_columns_;
  std::vector<int> component_euler_;
  std::vector<char> component_closed_;
};

}  // namespace vfd
