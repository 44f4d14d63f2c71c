#pragma once
// Headless, deterministic CPU rasteriser for triangle meshes: a perspective
// camera placed by azimuth, elevation and distance around the mesh, and a
// G-buffer per pixel (depth, face id, perspective-correct barycentric
// coordinates, normal and, when rasterised with a field, the screen-space
// projection of the surface field). Used by mesh field pictures and the NPR
// applications (hatching, texture synthesis).
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

/// Camera looking at the centre of the mesh's bounding box. The up axis is +y
/// (the usual OBJ convention); azimuth turns the eye about +y, counted from
/// +z towards +x; elevation lifts it above the xz-plane.
struct CameraOptions {
  /// Radians about +y from +z towards +x.
  double azimuth = 0.5;
  /// Radians above the xz-plane (in (-pi/2, pi/2)).
  double elevation = 0.35;
  /// Eye distance from the target in mesh units; 0 = fit the mesh's bounding
  /// sphere about the target into the view with a small margin.
  double distance = 0.0;
  /// Eye distance in diagonals of the mesh's bounding box, used when
  /// `distance` is 0 and this is positive (the command line's --view unit).
  double distance_diagonals = 0.0;
  /// Vertical field of view, radians.
  double fov_y = 0.6;
};

/// A perspective camera resolved for a mesh and an image size.
struct Camera {
  Vec3 eye = Vec3::Zero(), right = Vec3::UnitX(), up = Vec3::UnitY(), forward = -Vec3::UnitZ();
  double focal = 1.0;  // pixels per unit of tan(angle)
  int width = 0, height = 0;
  /// Camera-space depth (distance along forward) of a point.
  double depth(const Vec3& p) const { return (p - eye).dot(forward); }
  /// Pixel coordinates (x right, y down; pixel centres at +0.5) of a point in
  /// front of the camera.
  Vec2 project(const Vec3& p) const;
  /// Screen-space image of a tangent vector v at point p (pixels per unit of v).
  Vec2 projectVector(const Vec3& p, const Vec3& v) const;
};

/// Resolves the camera for `mesh` (its bounding box) and a width x height
/// image. Throws InvalidInputError for a non-positive size or an elevation
/// outside (-pi/2, pi/2).
Camera makeCamera(const Mesh& mesh, int width, int height, const CameraOptions& options = {});

/// Per-pixel surface data, row-major, top row first.
struct GBuffer {
  int width = 0, height = 0;
  /// Camera depth; +infinity where no surface.
  std::vector<float> depth;
  /// Face id, -1 where no surface.
  std::vector<int> face;
  /// Barycentric coordinates of the visible point in its face.
  std::vector<Vec3> bary;
  /// Unit normal (the face normal) of the visible point.
  std::vector<Vec3> normal;
  /// Screen-space image of the surface field at the visible point (pixels per
  /// unit of the field vector, x right, y down; Camera::projectVector), zero
  /// where no surface. Empty unless rasterised with a field.
  std::vector<Vec2> field;
  bool covered(int x, int y) const { return face[static_cast<size_t>(y) * width + x] >= 0; }
};

/// Rasterises every face (pixel centres sampled; a pixel takes the nearest
/// face, ties to the lower face id). Parallel over bands of rows, each pixel
/// seeing its faces in increasing id, so the result is bit-for-bit the same
/// for any `threads` (0 = all cores).
GBuffer rasterize(const Mesh& mesh, const Camera& camera, int threads = 1);

/// rasterize(field.mesh(), camera) plus GBuffer::field: the field evaluated
/// at each visible point (Eq. 10) and projected into the image. Per pixel
/// independent, so the result does not depend on `threads` (0 = all cores).
GBuffer rasterize(const VectorField& field, const Camera& camera, int threads = 0);

/// The screen-space image of a field at each covered pixel of `g` (as
/// GBuffer::field; `field` lives on the mesh `g` was rasterised from), e.g. a
/// second field over the same G-buffer. Independent of `threads`.
std::vector<Vec2> projectField(const VectorField& field, const Camera& camera, const GBuffer& g,
                               int threads = 0);

}  // namespace vfd
