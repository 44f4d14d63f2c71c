#pragma once
// Loading triangle meshes from OBJ, PLY (ASCII, binary little/big endian) and
// OFF, with repairs reported as named warnings, and saving PLY with optional
// per-vertex vectors and colours.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

/// What a repair did (each kind appears at most once per load; its message
/// gives the count and the first element concerned, in the file's numbering).
enum class MeshWarningKind {
  WeldedVertices,        ///< exactly coincident vertex positions were merged
  RepeatedVertexFace,    ///< faces naming the same vertex twice were dropped
  ZeroAreaFace,          ///< faces of zero area were dropped
  DuplicateFace,         ///< faces over the same vertices as an earlier face were dropped
  Reoriented,            ///< faces were flipped to agree with their component's orientation
  InsideOut,             ///< closed components wound inwards were flipped to face outwards
  NonManifoldVertex,     ///< vertices whose faces form several fans were split, one per fan
  UnreferencedVertices,  ///< vertices used by no face were dropped
  MultipleComponents,    ///< the mesh has more than one connected component (kept)
};

/// Short stable name of a warning kind ("zero-area-face", ...).
const char* toString(MeshWarningKind kind);

struct MeshWarning {
  MeshWarningKind kind;
  /// One line: what was found (count, first offending element) and what was done.
  std::string message;
};

/// 8-bit RGB colour.
using Rgb8 = std::array<std::uint8_t, 3>;

struct MeshLoadOptions {
  /// Merge vertices whose positions are bit-for-bit equal (OBJ seams, STL-like
  /// soups). Without it such meshes come apart along the duplicates.
  bool weld = true;
  /// Drop vertices that no face references (always done for vertices that
  /// become unreferenced by a repair; this also drops the file's own).
  bool drop_unreferenced = true;
  /// Flip closed components whose signed volume is negative so that their
  /// normals point outwards (counter-clockwise as seen from outside).
  bool orient_outward = true;
  /// A triangle is "zero-area" when |cross| <= tolerance * (longest edge)^2,
  /// i.e. its largest angle is within ~tolerance of pi.
  double zero_area_tolerance = 1e-14;
  /// Passed to the Mesh constructor.
  MeshBuildOptions build{};
};

struct MeshLoadResult {
  Mesh mesh;
  /// Repairs done, in the order they were made.
  std::vector<MeshWarning> warnings;
  /// Per-vertex 3D vectors (PLY properties vx vy vz) when the file has them,
  /// else empty. Indexed like mesh vertices.
  std::vector<Vec3> vectors;
  /// Per-vertex colours (PLY properties red green blue) when present, else empty.
  std::vector<Rgb8> colors;
  /// True when a warning of this kind was issued.
  bool has(MeshWarningKind kind) const;
};

/// Loads an OBJ (v/f lines; polygons, negative indices, v/vt/vn forms),
/// PLY (ascii, binary_little_endian, binary_big_endian; x y z of any scalar
/// type, vertex_indices/vertex_index list of any types; other elements and
/// properties skipped) or OFF file, chosen by extension or, failing that, by
/// content. Polygons are triangulated (a fan when convex, else ear clipping in
/// their plane); see MeshLoadOptions for repairs.
/// Throws IoError when the file is missing or unreadable or of an unknown
/// format, InvalidInputError for malformed or unusable content (empty, truncated,
/// index out of range, NaN/inf coordinate, non-manifold edge, non-orientable).
/// Messages are one line starting with the path.
MeshLoadResult loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});

struct SavePlyOptions {
  /// binary_little_endian when true, ascii otherwise.
  bool binary = true;
  /// Optional per-vertex 3D vectors written as double properties vx vy vz
  /// (empty: none; otherwise one per vertex).
  std::vector<Vec3> vectors;
  /// Optional per-vertex colours written as uchar red green blue (empty: none).
  std::vector<Rgb8> colors;
  /// Optional per-vertex texture coordinates written as float properties u v
  /// after the colours (empty: none; otherwise one per vertex).
  std::vector<Vec2> uv;
};

/// Writes the mesh as PLY (positions as double, faces as uchar/int lists),
/// atomically (temporary file + rename). Throws InvalidInputError when the
/// vectors, colours or texture coordinates do not have one entry per vertex, IoError when the file
/// cannot be written.
void savePly(const std::filesystem::path& path, const Mesh& mesh,
             const SavePlyOptions& options = {});

}  // namespace vfd
