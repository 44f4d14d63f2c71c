#pragma once
// Pictures of fields on curved meshes: the mesh rendered headless on the CPU
// (rasterizer.hpp) with a flow texture over the surface (a line integral
// convolution of white noise along the field projected into the image),
// diffuse shading, and the topology drawn on top in the colours of the planar
// pictures (field_picture.hpp): singularity dots, separatrices (incoming
// green, outgoing red) and periodic orbits, each only where visible; optionally
// the outlines of edit regions under the topology (region_outline.hpp).
// Deterministic: the same inputs and seed give the same pixels.
#include <cstdint>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/field/vector_field.hpp"
#include "vfd/images/image.hpp"
#include "vfd/render/rasterizer.hpp"
#include "vfd/render/region_outline.hpp"

namespace vfd {

struct MeshPictureOptions {
  /// Picture size in pixels.
  int width = 800;
  int height = 800;
  /// View (azimuth, elevation, distance; see CameraOptions).
  CameraOptions camera;
  /// LIC kernel half-length in pixels.
  int lic_length = 14;
  /// Seed of the noise texture.
  std::uint32_t seed = 1;
  /// Share of light that does not depend on the surface orientation.
  double ambient = 0.3;
  /// Background grey level (sRGB).
  float background = 0.92f;
  /// Dot radius and line width in pixels.
  double dot_radius = 5.0;
  double line_width = 2.0;
  bool draw_singularities = true;
  bool draw_separatrices = true;
  bool draw_periodic_orbits = true;
  /// Region outlines drawn on the surface under the topology, where visible.
  std::vector<RegionOutline> regions;
  /// Worker threads for the G-buffer's field and the texture (0 = all cores); the picture
  /// does not depend on it.
  int threads = 0;
};

/// RGB picture (sRGB, [0, 1]) of a field on its mesh and its topology.
/// Throws InvalidInputError for a non-positive size or a bad camera.
Image meshFieldPicture(const VectorField& field, const FieldTopology& topology,
                       const MeshPictureOptions& options = {});

}  // namespace vfd
