#include "vfd/core/field/trivial_connection.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "numerical/sparse_cholesky.hpp"
#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

constexpr double kTwoPiTc = 2.0 * std::numbers::pi;

// Angle of a 3D vector in a face frame.
double angleInFrame(const Frame& frame, const Vec3& d) {
  return std::atan2(d.dot(frame.e2), d.dot(frame.e1));
}

// Union-find over the primal vertices (boundary vertices of a component
// merged into one node) for the tree-cotree split.
struct PrimalForest {
  std::vector<int> parent;
  explicit PrimalForest(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

}  // namespace

DualChain chainOf(const DualPath& path) {
  DualChain c;
  c.reserve(path.size());
  for (int h : path) c.emplace_back(h, 1.0);
  return c;
}

TrivialConnectionSolver::TrivialConnectionSolver(std::shared_ptr<const Mesh> mesh,
                                                 const TrivialConnectionOptions& options)
    : mesh_(std::move(mesh)), threads_(options.threads) {
  if (!mesh_ || mesh_->numFaces() == 0) throw InvalidInputError("trivial connection: empty mesh");
  const Mesh& m = *mesh_;
  const int n = m.numVertices(), nf = m.numFaces(), ne = m.numEdges();

  // Cotan weights per edge, clamped from below.
  weights_.assign(ne, 0.0);
  for (int h = 0; h < m.numHalfedges(); ++h)
    weights_[m.edgeOf(h)] += halfCotangent(m, Mesh::faceOf(h), (Mesh::cornerOf(h) + 2) % 3);
  double sum = 0;
  int count = 0;
  for (double w : weights_)
    if (w > 0) sum += w, ++count;
  const double floor = options.min_weight * (count > 0 ? sum / count : 1.0);
  for (double& w : weights_) w = std::max(w, floor);

  levi_civita_.assign(ne, 0.0);
  for (int e = 0; e < ne; ++e) {
    const int h = m.edgeHalfedge(e);
    if (m.twin(h) < 0) continue;
    const Vec3 d = m.position(m.head(h)) - m.position(m.tail(h));
    levi_civita_[e] = angleInFrame(m.faceFrame(m.adjacentFace(h)), d) -
                      angleInFrame(m.faceFrame(Mesh::faceOf(h)), d);
  }

  // Components: Euler characteristic and whether closed.
  const std::vector<int>& comp = m.faceComponent();
  const int nc = m.numComponents();
  std::vector<int>& vertex_comp = vertex_component_;
  vertex_comp.assign(n, -1);
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) vertex_comp[m.face(f)[c]] = comp[f];
  component_euler_.assign(nc, 0);
  component_closed_.assign(nc, 1);
  for (int v = 0; v < n; ++v) {
    if (vertex_comp[v] < 0) continue;
    ++component_euler_[vertex_comp[v]];
    if (m.isBoundaryVertex(v)) component_closed_[vertex_comp[v]] = 0;
  }
  for (int e = 0; e < ne; ++e) --component_euler_[comp[Mesh::faceOf(m.edgeHalfedge(e))]];
  for (int f = 0; f < nf; ++f) ++component_euler_[comp[f]];

  // Dual spanning forest, breadth first from the lowest face of each component.
  tree_entry_.assign(nf, -1);
  tree_depth_.assign(nf, -1);
  tree_order_.clear();
  tree_order_.reserve(nf);
  std::vector<char> in_tree(ne, 0);
  std::vector<int> pinned;  // per closed component: its pinned vertex
  for (int root = 0; root < nf; ++root) {
    if (tree_depth_[root] >= 0) continue;
    if (component_closed_[comp[root]]) pinned.push_back(m.face(root)[0]);
    tree_depth_[root] = 0;
    size_t head = tree_order_.size();
    tree_order_.push_back(root);
    while (head < tree_order_.size()) {
      const int f = tree_order_[head++];
      for (int c = 0; c < 3; ++c) {
        const int h = 3 * f + c;
        const int g = m.adjacentFace(h);
        if (g < 0 || tree_depth_[g] >= 0) continue;
        tree_depth_[g] = tree_depth_[f] + 1;
        tree_entry_[g] = h;
        in_tree[m.edgeOf(h)] = 1;
        tree_order_.push_back(g);
      }
    }
  }

  // Unknowns: interior vertices except one pinned vertex per closed component.
  unknown_.assign(n, -1);
  std::vector<char> is_pinned(n, 0);
  for (int v : pinned) is_pinned[v] = 1;
  for (int v = 0; v < n; ++v)
    if (vertex_comp[v] >= 0 && !m.isBoundaryVertex(v) && !is_pinned[v]) unknown_[v] = rows_++;
  const int rows = rows_;
  // Per edge: the rows of its tail and head (kNoRow for boundary edges).
  edge_tail_unknown_.assign(ne, kNoRow);
  edge_head_unknown_.assign(ne, kNoRow);
  for (int e = 0; e < ne; ++e) {
    const int h = m.edgeHalfedge(e);
    if (m.twin(h) < 0) continue;
    edge_tail_unknown_[e] = unknown_[m.tail(h)];
    edge_head_unknown_[e] = unknown_[m.head(h)];
  }

  // Primal forest on the edges outside the dual tree; the rest are generators.
  PrimalForest forest(n + nc);
  auto node = [&](int v) { return m.isBoundaryVertex(v) ? n + vertex_comp[v] : v; };
  for (int e = 0; e < ne; ++e) {
    const int h = m.edgeHalfedge(e);
    if (m.twin(h) < 0 || in_tree[e]) continue;
    if (forest.unite(node(m.tail(h)), node(m.head(h)))) continue;
    DualPath cycle{h};
    const DualPath back = treePath(m.adjacentFace(h), Mesh::faceOf(h));
    cycle.insert(cycle.end(), back.begin(), back.end());
    generators_.push_back(std::move(cycle));
  }

  // C W C^T: the cotan Laplacian on the unknowns.
  if (rows > 0) {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(static_cast<size_t>(ne) * 4);
    for (int e = 0; e < ne; ++e) {
      const int h = m.edgeHalfedge(e);
      const int a = unknown_[m.tail(h)], b = unknown_[m.head(h)];
      const double w = weights_[e];
      if (a >= 0) trip.emplace_back(a, a, w);
      if (b >= 0) trip.emplace_back(b, b, w);
      if (a >= 0 && b >= 0) {
        trip.emplace_back(a, b, -w);
        trip.emplace_back(b, a, -w);
      }
    }
    Eigen::SparseMatrix<double> A(rows, rows);
    A.setFromTriplets(trip.begin(), trip.end());
    factor_ = std::make_unique<SparseCholesky<double>>(A, threads_);
    ++factorisations_;
    if (!factor_->ok())
      throw SolverError("trivial connection: factorising the cotan Laplacian failed");
  }
  generator_columns_.reserve(generators_.size());
  for (const DualPath& g : generators_) generator_columns_.push_back(column(chainOf(g)));
}

TrivialConnectionSolver::~TrivialConnectionSolver() = default;

double TrivialConnectionSolver::leviCivita(int h) const {
  const int e = mesh_->edgeOf(h);
  if (mesh_->twin(h) < 0) return 0.0;
  return mesh_->edgeHalfedge(e) == h ? levi_civita_[e] : -levi_civita_[e];
}

double TrivialConnectionSolver::crossing(const std::vector<double>& u, int h) const {
  const int e = mesh_->edgeOf(h);
  if (mesh_->twin(h) < 0) return 0.0;
  const double a = levi_civita_[e] + u[e];
  return mesh_->edgeHalfedge(e) == h ? a : -a;
}

double TrivialConnectionSolver::transport(const std::vector<double>& u,
                                          const DualPath& path) const {
  double s = 0;
  for (int h : path) s += crossing(u, h);
  return s;
}

double TrivialConnectionSolver::transport(const std::vector<double>& u,
                                          const DualChain& chain) const {
  double s = 0;
  for (const auto& [h, w] : chain) s += w * crossing(u, h);
  return s;
}

DualPath TrivialConnectionSolver::treePath(int from_face, int to_face) const {
  const Mesh& m = *mesh_;
  if (from_face < 0 || to_face < 0 || from_face >= m.numFaces() || to_face >= m.numFaces())
    throw InvalidInputError("trivial connection: face out of range");
  if (m.faceComponent()[from_face] != m.faceComponent()[to_face])
    throw InvalidInputError("trivial connection: faces " + std::to_string(from_face) + " and " +
                            std::to_string(to_face) + " are in different components");
  DualPath up, down;
  int a = from_face, b = to_face;
  while (a != b) {
    if (tree_depth_[a] >= tree_depth_[b]) {
      up.push_back(m.twin(tree_entry_[a]));
      a = Mesh::faceOf(tree_entry_[a]);
    } else {
      down.push_back(tree_entry_[b]);
      b = Mesh::faceOf(tree_entry_[b]);
    }
  }
  up.insert(up.end(), down.rbegin(), down.rend());
  return up;
}

std::vector<std::pair<int, double>> TrivialConnectionSolver::rowCoefficients(
    const DualChain& chain) const {
  // (edge, position in the chain): summed per edge in chain order, as a
  // dense accumulation would.
  std::vector<std::pair<int, int>> order;
  order.reserve(chain.size());
  for (size_t i = 0; i < chain.size(); ++i)
    if (mesh_->twin(chain[i].first) >= 0)
      order.emplace_back(mesh_->edgeOf(chain[i].first), static_cast<int>(i));
  std::sort(order.begin(), order.end());
  std::vector<std::pair<int, double>> coef;
  for (size_t i = 0; i < order.size();) {
    const int e = order[i].first;
    double c = 0.0;
    for (; i < order.size() && order[i].first == e; ++i) {
      const auto& [h, w] = chain[order[i].second];
      c += mesh_->edgeHalfedge(e) == h ? w : -w;
    }
    if (c != 0.0) coef.emplace_back(e, c);
  }
  return coef;
}

Eigen::VectorXd TrivialConnectionSolver::columnRhs(
    const std::vector<std::pair<int, double>>& coef) const {
  const Mesh& m = *mesh_;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(rows_);
  for (const auto& [e, c] : coef) {
    const int h = m.edgeHalfedge(e);
    const int x = unknown_[m.tail(h)], yv = unknown_[m.head(h)];
    if (yv >= 0) q[yv] += weights_[e] * c;
    if (x >= 0) q[x] -= weights_[e] * c;
  }
  return q;
}

TrivialConnectionSolver::PathColumn TrivialConnectionSolver::columnFrom(
    const std::vector<std::pair<int, double>>& coef, const Eigen::VectorXd* y) const {
  const int ne = mesh_->numEdges();
  PathColumn col;
  col.z.assign(ne, 0.0);
  size_t next = 0;
  for (int e = 0; e < ne; ++e) {
    const double c = next < coef.size() && coef[next].first == e ? coef[next++].second : 0.0;
    const int x = edge_tail_unknown_[e], yv = edge_head_unknown_[e];
    if (x == kNoRow) continue;  // boundary edge (then yv is kNoRow too)
    const double cy = y ? (yv >= 0 ? (*y)[yv] : 0.0) - (x >= 0 ? (*y)[x] : 0.0) : 0.0;
    col.z[e] = weights_[e] * (c - cy);
  }
  return col;
}

TrivialConnectionSolver::PathColumn TrivialConnectionSolver::column(const DualChain& chain) const {
  const std::vector<std::pair<int, double>> coef = rowCoefficients(chain);
  if (!factor_) return columnFrom(coef, nullptr);
  const Eigen::VectorXd y = factor_->solve(columnRhs(coef));
  return columnFrom(coef, &y);
}

std::vector<double> TrivialConnectionSolver::applyConstraints(
    std::vector<double> u, const std::vector<DualChain>& rows,
    const std::vector<const PathColumn*>& columns, const std::vector<double>& changes) const {
  const int k = static_cast<int>(rows.size());
  if (k == 0) return u;
  Eigen::MatrixXd S(k, k);
  for (int i = 0; i < k; ++i) {
    const std::vector<std::pair<int, double>> coef = rowCoefficients(rows[i]);
    for (int j = 0; j < k; ++j) {
      double s = 0;
      for (const auto& [e, c] : coef) s += c * columns[j]->z[e];
      S(i, j) = s;
    }
  }
  Eigen::VectorXd r(k);
  for (int i = 0; i < k; ++i) r[i] = changes[i];
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
  if (lu.rank() < k)
    throw InvalidInputError("trivial connection: the path constraints are dependent");
  const Eigen::VectorXd mu = lu.solve(r);
  for (int j = 0; j < k; ++j)
    for (size_t e = 0; e < u.size(); ++e) u[e] += columns[j]->z[e] * mu[j];
  return u;
}

Eigen::VectorXd TrivialConnectionSolver::prescriptionRhs(
    const IndexPrescription& prescription) const {
  const Mesh& m = *mesh_;
  const int n = m.numVertices();
  std::vector<int> k(n, 0);
  for (const auto& [v, index] : prescription.vertex_index) {
    if (v < 0 || v >= n)
      throw InvalidInputError("trivial connection: vertex " + std::to_string(v) +
                              " is out of range [0, " + std::to_string(n) + ")");
    k[v] += index;
  }
  // Sum of indices per closed component must be its Euler characteristic.
  std::vector<int> sums(component_euler_.size(), 0);
  for (const auto& [v, index] : prescription.vertex_index)
    if (vertex_component_[v] >= 0) sums[vertex_component_[v]] += index;
  for (size_t c = 0; c < sums.size(); ++c)
    if (component_closed_[c] && sums[c] != component_euler_[c])
      throw InvalidInputError("trivial connection: the indices on closed component " +
                              std::to_string(c) + " sum to " + std::to_string(sums[c]) +
                              ", but its Euler characteristic is " +
                              std::to_string(component_euler_[c]));
  Eigen::VectorXd b(rows_);
  for (int v = 0; v < n; ++v)
    if (unknown_[v] >= 0) b[unknown_[v]] = kTwoPiTc * k[v] - m.gaussianCurvature(v);
  return b;
}

std::vector<double> TrivialConnectionSolver::connectionFrom(const Eigen::VectorXd* lambda) const {
  const Mesh& m = *mesh_;
  std::vector<double> u(m.numEdges(), 0.0);
  if (lambda) {
    for (int e = 0; e < m.numEdges(); ++e) {
      const int x = edge_tail_unknown_[e], y = edge_head_unknown_[e];
      if (x == kNoRow && y == kNoRow) continue;
      u[e] = weights_[e] * ((y >= 0 ? (*lambda)[y] : 0.0) - (x >= 0 ? (*lambda)[x] : 0.0));
    }
  }
  // Generators: the nearest multiple of 2 pi (the least change).
  std::vector<double> changes;
  std::vector<const PathColumn*> cols;
  for (size_t g = 0; g < generators_.size(); ++g) {
    const double hol = transport(u, generators_[g]);
    changes.push_back(kTwoPiTc * std::round(hol / kTwoPiTc) - hol);
    cols.push_back(&generator_columns_[g]);
  }
  std::vector<DualChain> rows;
  for (const DualPath& g : generators_) rows.push_back(chainOf(g));
  return applyConstraints(std::move(u), rows, cols, changes);
}

std::vector<double> TrivialConnectionSolver::solve(const IndexPrescription& prescription) const {
  const Eigen::VectorXd b = prescriptionRhs(prescription);
  if (!factor_) return connectionFrom(nullptr);
  const Eigen::VectorXd lambda = factor_->solve(b);
  return connectionFrom(&lambda);
}

std::vector<double> TrivialConnectionSolver::solveTwisted(
    const IndexPrescription& prescription, const std::vector<DualChain>& chains,
    const std::function<std::vector<double>(const std::vector<double>&)>& angles) const {
  if (chains.empty()) {
    std::vector<double> u = solve(prescription);
    const std::vector<double> a = angles(u);  // before u is moved (argument order is unspecified)
    return twist(std::move(u), chains, a);
  }
  const Eigen::VectorXd b = prescriptionRhs(prescription);
  std::vector<std::vector<std::pair<int, double>>> coefs;
  for (const DualChain& c : chains) coefs.push_back(rowCoefficients(c));
  std::vector<PathColumn> columns;
  std::vector<double> u;
  if (factor_) {
    Eigen::MatrixXd B(rows_, 1 + static_cast<Eigen::Index>(chains.size()));
    B.col(0) = b;
    for (size_t i = 0; i < chains.size(); ++i) B.col(1 + i) = columnRhs(coefs[i]);
    const Eigen::MatrixXd Y = factor_->solveColumns(B);
    const Eigen::VectorXd lambda = Y.col(0);
    u = connectionFrom(&lambda);
    for (size_t i = 0; i < chains.size(); ++i) {
      const Eigen::VectorXd y = Y.col(1 + i);
      columns.push_back(columnFrom(coefs[i], &y));
    }
  } else {
    u = connectionFrom(nullptr);
    for (const auto& c : coefs) columns.push_back(columnFrom(c, nullptr));
  }
  // The angles first: in one call with std::move(u) the parameter may be
  // moved into before angles(u) runs (clang evaluates left to right).
  const std::vector<double> a = angles(u);
  return twistWith(std::move(u), chains, columns, a);
}

std::vector<double> TrivialConnectionSolver::sourcePotential(
    const std::vector<int>& vertices) const {
  const Mesh& m = *mesh_;
  const int n = m.numVertices();
  std::vector<double> b(n, 0.0), phi(n, 0.0);
  std::vector<int> count(component_euler_.size(), 0), size(component_euler_.size(), 0);
  for (int v : vertices) {
    if (v < 0 || v >= n)
      throw InvalidInputError("trivial connection: vertex " + std::to_string(v) +
                              " is out of range [0, " + std::to_string(n) + ")");
    b[v] += 1.0;
    if (vertex_component_[v] >= 0) ++count[vertex_component_[v]];
  }
  for (int v = 0; v < n; ++v)
    if (vertex_component_[v] >= 0) ++size[vertex_component_[v]];
  for (int v = 0; v < n; ++v) {
    const int c = vertex_component_[v];
    if (c >= 0 && component_closed_[c]) b[v] -= static_cast<double>(count[c]) / size[c];
  }
  if (!factor_) return phi;
  Eigen::VectorXd rhs(rows_);
  for (int v = 0; v < n; ++v)
    if (unknown_[v] >= 0) rhs[unknown_[v]] = b[v];
  const Eigen::VectorXd x = factor_->solve(rhs);
  for (int v = 0; v < n; ++v)
    if (unknown_[v] >= 0) phi[v] = x[unknown_[v]];
  return phi;
}

std::vector<double> TrivialConnectionSolver::twist(std::vector<double> u,
                                                   const std::vector<DualPath>& paths,
                                                   const std::vector<double>& angles) const {
  std::vector<DualChain> chains;
  for (const DualPath& p : paths) chains.push_back(chainOf(p));
  return twist(std::move(u), chains, angles);
}

std::vector<double> TrivialConnectionSolver::twist(std::vector<double> u,
                                                   const std::vector<DualChain>& paths,
                                                   const std::vector<double>& angles) const {
  std::vector<PathColumn> extra;
  if (paths.size() == angles.size() && u.size() == static_cast<size_t>(mesh_->numEdges())) {
    extra.reserve(paths.size());
    for (const DualChain& p : paths) extra.push_back(column(p));
  }
  return twistWith(std::move(u), paths, extra, angles);
}

std::vector<double> TrivialConnectionSolver::twistWith(std::vector<double> u,
                                                       const std::vector<DualChain>& paths,
                                                       const std::vector<PathColumn>& columns,
                                                       const std::vector<double>& angles) const {
  if (paths.size() != angles.size())
    throw InvalidInputError("trivial connection: " + std::to_string(paths.size()) + " paths but " +
                            std::to_string(angles.size()) + " angles");
  if (u.size() != static_cast<size_t>(mesh_->numEdges()))
    throw InvalidInputError("trivial connection: u has " + std::to_string(u.size()) +
                            " entries, the mesh " + std::to_string(mesh_->numEdges()) + " edges");
  if (paths.empty()) return u;
  std::vector<DualChain> rows;
  for (const DualPath& g : generators_) rows.push_back(chainOf(g));
  std::vector<const PathColumn*> cols;
  std::vector<double> changes(generators_.size(), 0.0);
  for (const PathColumn& c : generator_columns_) cols.push_back(&c);
  for (size_t i = 0; i < paths.size(); ++i) {
    rows.push_back(paths[i]);
    changes.push_back(angles[i]);
    cols.push_back(&columns[i]);
  }
  return applyConstraints(std::move(u), rows, cols, changes);
}

}  // namespace vfd
