#pragma once
// Regions of a mesh for editing: sets of faces, built from a design
// document's region (polygon, disk, face list or the whole domain), with the
// topological facts the editing operations need (components, boundary loops,
// simple connectivity, interior vertices). Works on any Mesh, plane or surface.
#include <vector>

#include "vfd/core/design.hpp"
#include "vfd/core/mesh.hpp"

namespace vfd {

/// A set of faces of one mesh: a per-face membership mask plus the sorted
/// list of member faces.
class FaceRegion {
 public:
  FaceRegion() = default;
  /// Empty region of a mesh with num_faces faces.
  explicit FaceRegion(int num_faces);
  /// Region from a face list (duplicates ignored). Throws InvalidInputError
  /// naming the first face id outside [0, num_faces).
  FaceRegion(int num_faces, const std::vector<int>& faces);
  /// Region from a membership mask (size = number of mesh faces).
  static FaceRegion fromMask(std::vector<char> mask);

  int numMeshFaces() const { return static_cast<int>(mask_.size()); }
  int size() const { return static_cast<int>(faces_.size()); }
  bool empty() const { return faces_.empty(); }
  bool contains(int f) const { return mask_[f] != 0; }
  /// Member faces in increasing order.
  const std::vector<int>& faces() const { return faces_; }
  const std::vector<char>& mask() const { return mask_; }

  void insert(int f);
  /// Faces in both regions (same mesh).
  FaceRegion intersection(const FaceRegion& other) const;
  /// Faces in this region and not in other.
  FaceRegion minus(const FaceRegion& other) const;
  bool operator==(const FaceRegion& other) const { return mask_ == other.mask_; }

 private:
  std::vector<char> mask_;
  std::vector<int> faces_;
};

/// Faces selected by a design document region. Polygon: faces whose centroid
/// lies inside the polygon (even-odd rule, document coordinates = the plane
/// mesh's x, y). Disk: faces whose centroid lies within the radius of the
/// centre (Euclidean on a planar mesh; on a surface the shortest path along
/// edges from the vertex nearest the centre, a close upper bound of the
/// geodesic distance). Faces: the listed faces. Whole: every face.
/// Throws InvalidInputError for a polygon with fewer than 3 vertices, a
/// polygon on a non-planar mesh, a non-positive radius, or a face id out of
/// range.
FaceRegion regionFromSpec(const Mesh& mesh, const Region& spec);

/// Every vertex of the region's faces, sorted.
std::vector<int> regionVertices(const Mesh& mesh, const FaceRegion& region);

/// Vertices strictly inside the region: not on the mesh boundary and with all
/// incident faces in the region. These are the vertices an operation that
/// keeps the region boundary fixed may change. Sorted.
std::vector<int> interiorVertices(const Mesh& mesh, const FaceRegion& region);

/// Boundary of a region: its boundary half-edges (in a region face, with the
/// neighbour across outside the region or absent), grouped into loops. Each
/// loop follows the boundary with the region on its left, so the head of each
/// half-edge is the tail of the next.
std::vector<std::vector<int>> regionBoundaryLoops(const Mesh& mesh, const FaceRegion& region);

/// Topological summary of a face set.
struct RegionTopology {
  int components = 0;      // edge-connected components of the faces
  int boundary_loops = 0;  // loops of regionBoundaryLoops
  int euler = 0;           // V - E + F of the faces and their edges/vertices
  bool pinched = false;    // some vertex has more than one boundary gap in its fan
  /// A single edge-connected disk: one component, one boundary loop,
  /// Euler characteristic 1 and no pinched vertex.
  bool simplyConnected() const {
    return components == 1 && boundary_loops == 1 && euler == 1 && !pinched;
  }
};
RegionTopology regionTopology(const Mesh& mesh, const FaceRegion& region);

/// Edge-connected components of the region: a label per mesh face (-1 outside
/// the region, 0..count-1 inside, numbered in order of their lowest face).
struct ComponentLabels {
  std::vector<int> label;
  int count = 0;
};
ComponentLabels regionComponents(const Mesh& mesh, const FaceRegion& region);

/// The edge-connected component of the region that contains face seed (empty
/// when seed is not in the region).
FaceRegion connectedComponent(const Mesh& mesh, const FaceRegion& region, int seed);

/// The region with its holes filled: every edge-connected component of the
/// complement that does not touch the mesh boundary is added, except (on a
/// mesh without boundary) the largest one, which is the outside. Holes that
/// contain a face of keep_out stay open.
FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region,
                     const std::vector<int>& keep_out = {});

/// The region grown by `rings` rings of faces sharing a vertex with it.
FaceRegion dilate(const Mesh& mesh, const FaceRegion& region, int rings = 1);

/// Face containing a point of a planar mesh (document coordinates, z
/// ignored), or -1 when the point is outside every face. Points on a shared
/// edge go to the lowest face id. Linear in the number of faces.
int locatePlanarFace(const Mesh& mesh, const Vec3& point);

}  // namespace vfd
