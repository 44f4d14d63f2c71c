#pragma once
// Per-vertex colours as 8-bit sRGB bytes: what `vfd texsynth` writes into a
// mesh's PLY and draws in its --render picture, so that the studio's preview
// of a surface synthesis is that picture byte for byte.
#include <cstdint>
#include <vector>

#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/utilities/types.hpp"
#include "vfd/images/image.hpp"

namespace vfd::cli {

/// `values`: c channels per vertex in [0, 1] of encoding `e`; grey is
/// repeated, alpha dropped, linear samples are sRGB-encoded, then rounded.
std::vector<Rgb8> vertexColourBytes(const std::vector<float>& values, int c, Encoding e);

/// The same bytes as colours in [0, 1] (byte / 255), as the render draws them.
std::vector<Vec3> vertexColoursOf(const std::vector<Rgb8>& bytes);

}  // namespace vfd::cli
