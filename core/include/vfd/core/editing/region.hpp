#pragma once
// Regions of a mesh for editing: sets of faces, built from a region
// specification (polygon, disk, face list or the whole domain), with the
// topological facts the editing operations need (components, boundary loops,
// simple connectivity, interior vertices). Works on any Mesh, plane or surface.
#include <cstdint>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

/// A set of faces of one mesh: a per-face membership bit plus the sorted list
/// of member faces. Bits (not bytes) keep a region of a 131K-face mesh at
/// 16 KiB, so building one costs little more than its faces; every operation
/// below costs O(size + mesh faces / 64).
class FaceRegion {
 public:
  FaceRegion() = default;
  /// Empty region of a mesh with num_faces faces.
  explicit FaceRegion(int num_faces);
  /// Region from a face list in any order (duplicates ignored). Throws
  /// InvalidInputError naming the first face id outside [0, num_faces).
  FaceRegion(int num_faces, const std::vector<int>& faces);
  /// Region from a membership mask (size = number of mesh faces).
  static FaceRegion fromMask(const std::vector<char>& mask);

  int numMeshFaces() const { return num_faces_; }
  int size() const { return static_cast<int>(faces_.size()); }
  bool empty() const { return faces_.empty(); }
  bool contains(int f) const { return (bits_[f >> 6] >> (f & 63)) & 1u; }
  /// Position of member face f in faces(), in constant time (f must be a
  /// member): per-face data of a region lives in arrays of the region's size.
  int indexOf(int f) const {
    const uint64_t below = (uint64_t{1} << (f & 63)) - 1;
    return rank_[f >> 6] + popcount(bits_[f >> 6] & below);
  }
  /// Member faces in increasing order.
  const std::vector<int>& faces() const { return faces_; }
  /// Membership mask, one char per mesh face (linear in the mesh size).
  std::vector<char> mask() const;

  void insert(int f);
  void erase(int f);
  /// Faces in both regions (same mesh).
  FaceRegion intersection(const FaceRegion& other) const;
  /// Faces in this region and not in other.
  FaceRegion minus(const FaceRegion& other) const;
  /// Faces in either region (same mesh).
  FaceRegion united(const FaceRegion& other) const;
  bool operator==(const FaceRegion& other) const {
    return num_faces_ == other.num_faces_ && bits_ == other.bits_;
  }

 private:
  // Set bits of x, inline: without -mpopcnt std::popcount is a library call,
  // and indexOf sits in the inner loops over a region's faces.
  static int popcount(uint64_t x) {
    x -= (x >> 1) & 0x5555555555555555u;
    x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
    x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
    return static_cast<int>((x * 0x0101010101010101u) >> 56);
  }
  // Recomputes faces_ and rank_ from bits_.
  void index();
  int num_faces_ = 0;
  std::vector<uint64_t> bits_;  // bit f % 64 of word f / 64: face f is a member
  std::vector<int> rank_;       // members in the words before each word
  std::vector<int> faces_;
};

/// A region as a design document (or an editing operation) specifies it;
/// regionFromSpec turns it into the faces of a mesh.
struct RegionSpec {
  enum class Kind { Whole, Polygon, Disk, Faces };
  Kind kind = Kind::Whole;
  std::vector<Vec3> polygon;   // Polygon: vertices (document coordinates)
  Vec3 center = Vec3::Zero();  // Disk
  double radius = 0.0;         // Disk (geodesic on meshes)
  std::vector<int> faces;      // Faces
};

/// Faces selected by a region specification. Polygon: faces whose centroid
/// lies inside the polygon (even-odd rule, document coordinates = the plane
/// mesh's x, y). Disk: faces whose centroid lies within the radius of the
/// centre (Euclidean on a planar mesh; on a surface the shortest path along
/// edges from the vertex nearest the centre, a close upper bound of the
/// geodesic distance). Faces: the listed faces. Whole: every face.
/// Throws InvalidInputError for a polygon with fewer than 3 vertices, a
/// polygon on a non-planar mesh, a non-positive radius, or a face id out of
/// range.
FaceRegion regionFromSpec(const Mesh& mesh, const RegionSpec& spec);

/// Faces of a planar mesh whose centroid lies within `radius` of at least one
/// of the centres (x and y; the test of a planar disk region); none when
/// radius <= 0.
FaceRegion planarDiskFaces(const Mesh& mesh, const std::vector<Vec3>& centres, double radius);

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

/// Edge-connected components of the region: label[i] is the component of
/// faces()[i], numbered 0..count-1 in order of their lowest face.
struct ComponentLabels {
  std::vector<int> label;
  int count = 0;
};
ComponentLabels regionComponents(const Mesh& mesh, const FaceRegion& region);

/// Components, boundary loops and Euler characteristics of a face set, found
/// together in one pass over its faces: what regionTopology, conleyIndex and
/// fillHoles each need, computed once when one caller needs several.
struct RegionStructure {
  ComponentLabels components;
  /// regionBoundaryLoops, and the component each loop bounds.
  std::vector<std::vector<int>> loops;
  std::vector<int> loop_component;
  /// Euler characteristic of each component taken on its own (a vertex
  /// shared by two components counts in both).
  std::vector<int> component_euler;
  RegionTopology topology;
};
RegionStructure regionStructure(const Mesh& mesh, const FaceRegion& region);
/// The same with the components already known (regionComponents, or one
/// label 0 per face for a region known to be connected, such as a
/// connectedComponent result).
RegionStructure regionStructure(const Mesh& mesh, const FaceRegion& region,
                                ComponentLabels components);

/// The edge-connected component of the region that contains face seed (empty
/// when seed is not in the region).
FaceRegion connectedComponent(const Mesh& mesh, const FaceRegion& region, int seed);

/// The region with its holes filled: every edge-connected component of the
/// complement that does not touch the mesh boundary is added, except (on a
/// mesh without boundary) the largest one, which is the outside. Holes that
/// contain a face of keep_out stay open.
FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region,
                     const std::vector<int>& keep_out = {});
/// The same with the region's structure (regionStructure) already computed.
FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region, const RegionStructure& structure,
                     const std::vector<int>& keep_out = {});

/// The region grown by `rings` rings of faces sharing a vertex with it.
FaceRegion dilate(const Mesh& mesh, const FaceRegion& region, int rings = 1);

/// Face containing a point of a planar mesh (document coordinates, z
/// ignored), or -1 when the point is outside every face. Points on a shared
/// edge go to the lowest face id. Linear in the number of faces.
int locatePlanarFace(const Mesh& mesh, const Vec3& point);

}  // namespace vfd
