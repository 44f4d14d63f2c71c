#pragma once
// Pictures of meshes carrying per-vertex colours (texture synthesis, painted
// surfaces): the mesh rasterised headless (rasterizer.hpp), each visible
// point's colour interpolated from its face's vertices and shaded with the
// diffuse light of the mesh field pictures (mesh_picture.hpp).
#include <vector>

#include "vfd/core/mesh/mesh.hpp"
#include "vfd/images/image.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct VertexColorPictureOptions {
  /// Picture size in pixels.
  int width = 800;
  int height = 800;
  /// View (azimuth, elevation, distance; see CameraOptions).
  CameraOptions camera;
  /// Share of light that does not depend on the surface orientation.
  double ambient = 0.35;
  /// Background grey level (sRGB).
  float background = 0.92f;
  /// Worker threads of the rasteriser (0 = all); the picture does not depend on it.
  int threads = 0;
};

/// RGB picture (sRGB, [0, 1]) of the mesh with one colour per vertex (sRGB,
/// [0, 1]). Throws InvalidInputError when the colours are not one per vertex,
/// for a non-positive size or a bad camera.
Image vertexColorPicture(const Mesh& mesh, const std::vector<Vec3>& colors,
                         const VertexColorPictureOptions& options = {});

}  // namespace vfd
