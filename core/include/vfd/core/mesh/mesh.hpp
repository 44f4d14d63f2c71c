#pragma once
// Triangle mesh with adjacency built once. A planar domain is a Mesh with z = 0
// whose faces are wound so that the normal is -z (counter-clockwise on screen
// in the document's y-down pixel coordinates); its vertex and face frames are
// then exactly e1 = +x, e2 = n x e1 = -y, and every local 2D computation is
// right-handed about the normal for planes and surfaces alike.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vfd/core/mesh/vertex_fan.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "vfd/core/utilities/types.hpp"

namespace vfd {

/// Tangent frame: orthonormal e1, e2 with e2 = n x e1.
struct Frame {
  Vec3 e1{1, 0, 0};
  Vec3 e2{0, 1, 0};
  Vec3 n{0, 0, 1};
  /// 3D vector -> local 2D coordinates (drops the normal component).
  Vec2 toLocal(const Vec3& v) const { return {v.dot(e1), v.dot(e2)}; }
  /// Local 2D coordinates -> 3D vector in the tangent plane.
  Vec3 toWorld(const Vec2& v) const { return v.x() * e1 + v.y() * e2; }
};

/// Frame for a unit normal n: e1 is the projection of +x (or +y when n is
/// nearly parallel to x) onto the tangent plane. Deterministic, so a vertex and
/// a face with the same normal get bit-identical frames.
Frame frameFromNormal(const Vec3& n);

/// Options for building a Mesh from raw arrays.
struct MeshBuildOptions {
  /// A vertex whose total angle differs from 2*pi by less than this (radians)
  /// is treated as Euclidean: r is set to exactly 1.
  double euclidean_tolerance = 1e-9;
  /// A 1-ring whose neighbours lie within this distance (relative to the mean
  /// edge length) of the tangent plane is "flat": its normalized half-edge
  /// angles come from atan2 in the vertex frame instead of cumulative angles,
  /// so that a planar mesh reproduces the piecewise-linear field bit-for-bit.
  double flat_tolerance = 1e-12;
  /// Worker threads for building adjacency and geometry (0 = all hardware
  /// threads). The result does not depend on it.
  int threads = 0;
};

/// Triangle mesh (manifold, consistently oriented) with half-edge adjacency.
///
/// Half-edge h = 3*f + c runs from corner c of face f to corner (c+1)%3.
/// Throws InvalidInputError when the triangles are not a consistently oriented
/// edge-manifold (mesh_io repairs or reports before it gets here).
class Mesh {
 public:
  Mesh() = default;
  /// positions: n x 3, triangles: m x 3 vertex indices (0-based).
  Mesh(std::vector<Vec3> positions, std::vector<Eigen::Vector3i> triangles,
       const MeshBuildOptions& options = {});

  // ---- sizes and raw data
  int numVertices() const { return static_cast<int>(positions_.size()); }
  int numFaces() const { return static_cast<int>(faces_.size()); }
  int numEdges() const { return num_edges_; }
  int numHalfedges() const { return 3 * numFaces(); }
  const std::vector<Vec3>& positions() const { return positions_; }
  const std::vector<Eigen::Vector3i>& faces() const { return faces_; }
  const Vec3& position(int v) const { return positions_[v]; }
  const Eigen::Vector3i& face(int f) const { return faces_[f]; }

  // ---- half-edges
  static int faceOf(int h) { return h / 3; }
  static int cornerOf(int h) { return h % 3; }
  static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int prev(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  int tail(int h) const { return faces_[h / 3][h % 3]; }
  int head(int h) const { return faces_[h / 3][(h % 3 + 1) % 3]; }
  // On a plane grid (makePlaneGrid) the adjacency is computed from the ids
  // (gridTwin and the others below) instead of read from arrays: a 1025^2 grid
  // would otherwise write ~100 MB of twins, edge ids and fans. Both give the
  // same answers (tests/core/mesh/test_mesh.cpp compares every accessor with
  // the generic construction).

  /// Opposite half-edge, or -1 on the boundary.
  int twin(int h) const { return grid_nx_ > 0 ? gridTwin(h) : twin_[h]; }
  /// Undirected edge id of a half-edge (0..numEdges-1).
  int edgeOf(int h) const { return grid_nx_ > 0 ? gridEdgeOf(h) : edge_of_[h]; }
  /// One half-edge of an edge (the one with a face; its twin may be -1).
  int edgeHalfedge(int e) const { return grid_nx_ > 0 ? gridEdgeHalfedge(e) : edge_halfedge_[e]; }
  bool isBoundaryEdge(int e) const { return twin(edgeHalfedge(e)) < 0; }
  /// Neighbouring face across the edge of half-edge h, or -1.
  int adjacentFace(int h) const {
    const int t = twin(h);
    return t < 0 ? -1 : t / 3;
  }

  // ---- vertex 1-rings
  bool isBoundaryVertex(int v) const {
    return grid_nx_ > 0 ? gridBoundaryVertex(v) : is_boundary_vertex_[v] != 0;
  }
  /// Outgoing half-edges of v in counter-clockwise order (about the normal).
  /// For a boundary vertex the fan starts at the boundary half-edge whose
  /// face is first in ccw order; the last entry's prev() ends on the boundary.
  VertexFan outgoing(int v) const {
    if (grid_nx_ > 0) {
      const int c = gridVertexClass(v), j = v / (grid_nx_ + 1), i = v - j * (grid_nx_ + 1);
      return {grid_fans_[c].data(), grid_fan_sizes_[c], 6 * (j * grid_nx_ + i)};
    }
    return {fan_.data() + fan_start_[v], fan_start_[v + 1] - fan_start_[v], 0};
  }

  // ---- topology
  int eulerCharacteristic() const { return numVertices() - numEdges() + numFaces(); }
  /// Boundary loops as vertex cycles (each loop follows boundary half-edges).
  const std::vector<std::vector<int>>& boundaryLoops() const { return boundary_loops_; }
  int numComponents() const { return num_components_; }
  /// Component id per face.
  const std::vector<int>& faceComponent() const { return face_component_; }
  /// True when every face normal is parallel to z and z == 0 (a plane domain).
  bool isPlanar() const { return planar_; }
  /// Cells (nx, ny) when the mesh was built by makePlaneGrid, whose layout is
  /// then known in closed form: vertex j (nx + 1) + i at (w i / nx, h j / ny),
  /// faces 2 (j nx + i) and 2 (j nx + i) + 1 in cell (i, j). (0, 0) for any
  /// other mesh.
  Eigen::Vector2i gridCells() const { return {grid_nx_, grid_ny_}; }

  // ---- geometry
  const Vec3& faceNormal(int f) const { return face_frames_[faceSlot(f)].n; }
  double faceArea(int f) const { return face_areas_[faceSlot(f)]; }
  const Frame& faceFrame(int f) const { return face_frames_[faceSlot(f)]; }
  const Vec3& vertexNormal(int v) const { return vertex_frames_[vertexSlot(v)].n; }
  const Frame& vertexFrame(int v) const { return vertex_frames_[vertexSlot(v)]; }
  /// Interior angle of face f at corner c (radians).
  double cornerAngle(int f, int c) const { return corner_angles_[3 * faceSlot(f) + c]; }
  /// Total vertex angle theta(v) (Definition 6.4).
  double totalAngle(int v) const {
    return vertex_mask_ == 0 ? grid_class_totals_[gridVertexClass(v)] : total_angles_[v];
  }
  /// r = theta / 2pi for interior vertices, exactly 1 for Euclidean (within
  /// tolerance) and boundary vertices (docs/design.md §4).
  double angleScale(int v) const { return angle_scale_[vertexSlot(v)]; }
  bool isEuclidean(int v) const { return angleScale(v) == 1.0; }
  /// Gaussian curvature 2pi - theta(v) (0 on the boundary: geodesic curvature
  /// is not counted here).
  double gaussianCurvature(int v) const;
  /// Normalized angle (Polthier-Schmies) of half-edge h in the tangent space of
  /// its tail vertex, measured counter-clockwise from the vertex frame's e1.
  double halfedgeAngle(int h) const { return halfedge_angles_[halfedgeSlot(h)]; }
  /// Position of corner c of face f in the face frame (relative to corner 0).
  const Vec2& cornerLocal(int f, int c) const { return corner_local_[3 * faceSlot(f) + c]; }
  /// Rotation angle (radians) that carries a vector from the tangent space of
  /// the vertex at corner c into the frame of face f along the corner's first
  /// edge (c -> c+1): the transport mu of Eq. 10 at Euclidean angle 0. Exactly
  /// 0 on a planar mesh. cos/sin are cached.
  double cornerTransport(int f, int c) const {
    return zero_transport_ ? 0.0 : corner_transport_[3 * f + c];
  }
  double cornerTransportCos(int f, int c) const {
    return zero_transport_ ? 1.0 : corner_transport_cs_[3 * f + c].x();
  }
  double cornerTransportSin(int f, int c) const {
    return zero_transport_ ? 0.0 : corner_transport_cs_[3 * f + c].y();
  }
  /// True when all three vertices of f are Euclidean: the interpolated field is
  /// then exactly affine in the face (planar meshes: every face).
  bool isLinearFace(int f) const;
  double meanEdgeLength() const { return mean_edge_length_; }
  /// Axis-aligned bounding box.
  Vec3 bboxMin() const { return bbox_min_; }
  Vec3 bboxMax() const { return bbox_max_; }
  double bboxDiagonal() const { return (bbox_max_ - bbox_min_).norm(); }

 private:
  friend Mesh makePlaneGrid(double width, double height, int nx, int ny);
  struct GridTag {};
  /// The triangles of makePlaneGrid (nx x ny cells, two faces per cell in
  /// row-major cell order): adjacency in closed form, identical to the generic
  /// construction (tested), geometry as usual.
  Mesh(GridTag, std::vector<Vec3> positions, std::vector<Eigen::Vector3i> triangles, int nx, int ny,
       const MeshBuildOptions& options);

  void validate(int threads, bool check_faces = true) const;
  void buildAdjacency(int threads);
  void buildGridAdjacency(int nx, int ny);
  void numberEdges(int threads);
  void buildBoundaryLoops(int threads);
  // bounds = false: bbox_min_, bbox_max_ and planar_ are set already.
  void buildGeometry(const MeshBuildOptions& options, bool bounds = true);
  bool buildUniformGridGeometry(int nx, int ny, const MeshBuildOptions& options);
  void computeBounds(int threads);
  bool computeFaceGeometry(int f);
  bool computeVertexGeometry(int v, const MeshBuildOptions& options, double flat_tolerance,
                             std::vector<int>& scratch);

  // Where the quantities of a face, half-edge or vertex are stored. Every
  // element has its own slot, except on a uniform grid (makePlaneGrid with
  // bit-identical cell edges), where all faces of one parity are translated
  // copies of faces 0 and 1 and all vertices share one frame and angle scale:
  // its per-face, per-half-edge and vertex-frame arrays then hold 2, 6 and 1
  // entries (face_mask_ 1, vertex_mask_ 0), which saves most of the memory and
  // time of a big grid. Masks of -1 (all bits) give every element its own.
  int faceSlot(int f) const { return f & face_mask_; }
  int halfedgeSlot(int h) const { return h - 3 * (faceOf(h) & ~face_mask_); }
  int vertexSlot(int v) const { return v & vertex_mask_; }

  // The closed-form adjacency of a plane grid of nx x ny cells (grid_nx_ > 0).
  // Cell q = j nx + i holds faces 2q (v00, v01, v10) and 2q + 1 (v10, v01,
  // v11), so its half-edges 6q + k run
  //   0: v00->v01 (left)   1: v01->v10 (diagonal)   2: v10->v00 (bottom)
  //   3: v10->v01 (diag.)  4: v01->v11 (top)        5: v11->v10 (right).
  int gridTwin(int h) const {
    const int q = h / 6, nx = grid_nx_;
    switch (h - 6 * q) {
      case 0:
        return q % nx != 0 ? h - 1 : -1;
      case 1:
        return h + 2;
      case 2:
        return q >= nx ? h - 6 * nx + 2 : -1;
      case 3:
        return h - 2;
      case 4:
        return q < nx * (grid_ny_ - 1) ? h + 6 * nx - 2 : -1;
      default:
        return (q + 1) % nx != 0 ? h + 1 : -1;
    }
  }
  // Edges are numbered in order of their first half-edge (the one without a
  // twin or with the larger twin), as the generic construction numbers them:
  // cell (i, j) owns its half-edges 1, 4 and 5, and 0 when i = 0 and 2 when
  // j = 0, so the cells before it own 3 q + j + (i > 0) + (j == 0 ? i : nx).
  int gridEdgeOf(int h) const {
    const int nx = grid_nx_;
    int q = h / 6, k = h - 6 * q;
    if (k == 3) {
      k = 1;  // the diagonal's first half-edge
    } else if (k == 0 && q % nx != 0) {
      --q;  // the right side of the cell to the left
      k = 5;
    } else if (k == 2 && q >= nx) {
      q -= nx;  // the top of the cell below
      k = 4;
    }
    const int j = q / nx, i = q - j * nx;
    const int first = 3 * q + j + (i > 0) + (j == 0 ? i : nx), left = i == 0;
    switch (k) {
      case 0:
        return first;
      case 1:
        return first + left;
      case 2:
        return first + left + 1;
      case 4:
        return first + left + 1 + (j == 0);
      default:
        return first + left + 2 + (j == 0);
    }
  }
  // The inverse: the first row's cells own 5 (the first) and 4 edges, the
  // other rows' 4 and 3.
  int gridEdgeHalfedge(int e) const {
    const int nx = grid_nx_, first_row = 4 * nx + 1;
    int j, i, k;
    if (e < first_row) {
      j = 0;
      if (e < 5) {
        i = 0;
        k = e < 2 ? e : e + 1 - (e == 2);  // 0 1 2 4 5
      } else {
        i = 1 + (e - 5) / 4;
        const int r = (e - 5) % 4;
        k = r < 2 ? r + 1 : r + 2;  // 1 2 4 5
      }
    } else {
      const int t = e - first_row, row = 3 * nx + 1;
      j = 1 + t / row;
      const int r = t % row;
      if (r < 4) {
        i = 0;
        k = r < 2 ? r : r + 2;  // 0 1 4 5
      } else {
        i = 1 + (r - 4) / 3;
        const int s = (r - 4) % 3;
        k = s == 0 ? 1 : s + 3;  // 1 4 5
      }
    }
    return 6 * (j * nx + i) + k;
  }
  // Vertex (i, j) = j (nx + 1) + i is of class 3 cj + ci, ci = 0 at i = 0,
  // 2 at i = nx and 1 between (cj likewise): the fans of one class are
  // translated copies of each other.
  int gridVertexClass(int v) const {
    const int row = grid_nx_ + 1, j = v / row, i = v - j * row;
    return 3 * (j == 0 ? 0 : (j == grid_ny_ ? 2 : 1)) + (i == 0 ? 0 : (i == grid_nx_ ? 2 : 1));
  }
  bool gridBoundaryVertex(int v) const { return gridVertexClass(v) != 4; }

  std::vector<Vec3> positions_;
  std::vector<Eigen::Vector3i> faces_;
  LargeArray<int> twin_, edge_of_, edge_halfedge_;
  int num_edges_ = 0;
  // Vertex fans in CSR form: fan_[fan_start_[v] .. fan_start_[v + 1]).
  LargeArray<int> fan_start_, fan_;
  LargeArray<char> is_boundary_vertex_;
  std::vector<std::vector<int>> boundary_loops_;
  int num_components_ = 0;
  std::vector<int> face_component_;
  bool planar_ = false;
  int grid_nx_ = 0, grid_ny_ = 0;  // makePlaneGrid's cells, 0 otherwise
  // A grid's fans per vertex class, relative to the vertex's 6 (j nx + i).
  std::array<std::array<int, 6>, 9> grid_fans_{};
  std::array<int, 9> grid_fan_sizes_{};
  // A uniform grid's total angle per vertex class (vertex_mask_ == 0).
  std::array<double, 9> grid_class_totals_{};
  int face_mask_ = -1, vertex_mask_ = -1;  // see faceSlot

  // Normals are the frames' n.
  LargeArray<double> face_areas_;
  LargeArray<Frame> face_frames_, vertex_frames_;
  LargeArray<double> corner_angles_, total_angles_, angle_scale_, halfedge_angles_;
  LargeArray<Vec2> corner_local_;
  // Not stored when every corner transport is exactly 0 (planar meshes).
  bool zero_transport_ = false;
  LargeArray<double> corner_transport_;
  LargeArray<Vec2> corner_transport_cs_;
  double mean_edge_length_ = 0;
  Vec3 bbox_min_{0, 0, 0}, bbox_max_{0, 0, 0};
};

/// A point on the surface: face and barycentric coordinates (sum to 1).
struct SurfacePoint {
  int face = -1;
  Vec3 bary{1.0 / 3, 1.0 / 3, 1.0 / 3};
  /// 3D position.
  Vec3 position(const Mesh& mesh) const;
  /// Position in the face frame (relative to corner 0, as Mesh::cornerLocal).
  Vec2 local(const Mesh& mesh) const;
};

}  // namespace vfd
