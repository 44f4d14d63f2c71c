#pragma once
// Geodesic distance on a triangle mesh by fast marching (Kimmel and Sethian
// 1998): a Dijkstra-like sweep whose triangle update solves for a planar wave
// front through two known vertices, with obtuse corners split by a virtual
// edge to a vertex found by unfolding the neighbouring triangles into the
// corner's plane (so every update happens in an acute triangle).
#include <limits>
#include <memory>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"
#include "vfd/core/utilities/large_array.hpp"

namespace vfd {

/// Local solver of the triangle update.
enum class Wavefront {
  /// Kimmel-Sethian: a planar front through the two known vertices.
  Planar,
  /// A circular front from a virtual source unfolded into the triangle's
  /// plane (exact on the plane and on developable surfaces; more accurate
  /// near a point source).
  Circular,
};

struct FastMarchingOptions {
  /// Local update; both use the same obtuse-corner unfolding.
  Wavefront wavefront = Wavefront::Circular;
  /// Split obtuse corners by unfolding (Kimmel-Sethian §4). Without it an
  /// obtuse corner falls back to edge (Dijkstra) updates more often.
  bool unfold_obtuse = true;
  /// Start the 1-rings of the source face's vertices at their straight-line
  /// distance (not only the face's own three vertices).
  bool seed_one_ring = true;
  /// Maximum number of triangles unfolded while searching for the virtual
  /// vertex of one obtuse corner.
  int max_unfold_steps = 12;
  /// Vertices farther than this (mesh units) are left at infinity and the
  /// sweep stops there. Infinity marches the whole component.
  double max_distance = std::numeric_limits<double>::infinity();
  /// Worker threads for the constructor's per-corner and per-face set-up
  /// (0 = all hardware threads); the result does not depend on it.
  int threads = 0;
};

/// Fast marching solver for one mesh. The constructor precomputes the corner
/// geometry and the virtual (unfolded) vertices of obtuse corners once; each
/// distance() call is then a single sweep. Thread-safe for concurrent
/// distance() calls.
class FastMarching {
 public:
  /// Throws InvalidInputError when mesh is null.
  explicit FastMarching(std::shared_ptr<const Mesh> mesh, const FastMarchingOptions& options = {});

  const Mesh& mesh() const { return *mesh_; }

  /// Geodesic distance (mesh units) from a surface point to every vertex;
  /// infinity for vertices in other components or beyond max_distance. The
  /// source face's vertices (and their 1-rings, see seed_one_ring) start at
  /// their straight-line distance.
  /// Throws InvalidInputError when the point's face is out of range.
  std::vector<double> distance(const SurfacePoint& source) const;

  /// Distance from several points at once (the minimum over them).
  std::vector<double> distance(const std::vector<SurfacePoint>& sources) const;

  /// Number of obtuse corners that found a virtual vertex by unfolding.
  int splitCorners() const { return split_corners_; }

 private:
  // A triangle update at vertex P from two known vertices X, Y (X then Y
  // counter-clockwise about P), in the frame of the edge X -> Y: X at the
  // origin, Y at (l, 0), P at (px, py) with py > 0 (P is left of X -> Y).
  // Not initialised: the constructor writes every field (these fill tens
  // of megabytes).
  struct Tri {
    double l, inv2l;  // |Y - X| and 1 / (2 |Y - X|)
    double px, py;
  };
  // Internal face (faces renumbered in the order the renumbered vertices
  // first touch them). Corner c is vertex v[c] = P, A = v[c+1], B = v[c+2].
  struct Face {
    int v[3];
    int split[3];   // per corner: index into splits_ or -1
    double len[3];  // len[c] = |v[c+1] - v[c]|
    Tri tri[3];     // corner c's update from (A, B)
  };
  // An obtuse corner P split by the virtual vertex D unfolded into its cone:
  // the virtual triangles (A, D) and (D, B).
  struct Split {
    int p = -1, a = -1, b = -1, d = -1;
    double ld = 0;  // |D - P| in the unfolding
    Tri ad, db;
  };
  double triUpdate(const Tri& t, double t1, double t2) const;

  std::shared_ptr<const Mesh> mesh_;
  FastMarchingOptions options_;
  // Vertex ids below are internal: vertices are renumbered along a Morton
  // curve of their positions so that a sweep touches nearby memory.
  LargeArray<int> to_internal_, to_original_;
  LargeArray<Face> faces_;
  // For every internal vertex, its fan as 4 * internal face + its corner (CSR).
  LargeArray<int> fan_start_, fan_;
  std::vector<Split> splits_;
  // For every internal vertex D, the splits that use D as virtual vertex (CSR).
  std::vector<int> virtual_start_, virtual_splits_;
  int split_corners_ = 0;
};

/// One-shot convenience: builds a FastMarching and runs one sweep.
std::vector<double> fastMarchingDistance(std::shared_ptr<const Mesh> mesh,
                                         const SurfacePoint& source,
                                         const FastMarchingOptions& options = {});

}  // namespace vfd
