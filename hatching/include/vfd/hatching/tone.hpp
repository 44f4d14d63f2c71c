#pragma once
// Tone of a hatched picture from lighting: a key light from the camera's upper
// left and the darkness of each visible point rising with 1 - N.L, N the
// normal interpolated from the mesh's vertex normals (turned towards the
// camera) so that tone is smooth across faces.
#include <vector>

#include "vfd/core/mesh/mesh.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct ToneOptions {
  /// Tone where 1 - N.L = 0 (lit head-on) and where 1 - N.L = 2 (facing away).
  double lightest = 0.04;
  double darkest = 0.95;
  /// Contrast of the S-shaped ramp in between (1 = linear in 1 - N.L,
  /// larger: lit parts lighter and shadows darker).
  double contrast = 1.0;
};

/// Unit direction towards the key light (world), from the camera's upper left
/// and in front of the picture plane.
Vec3 keyLight(const Camera& camera);

/// Per pixel 1 - N.L in [0, 2] (N interpolated, facing the camera), 0 where
/// no surface. Independent of `threads` (0 = all cores).
std::vector<float> unlitAmount(const Mesh& mesh, const Camera& camera, const GBuffer& g,
                               int threads = 1);

/// Tone in [0, 1] of 1 - N.L (`unlit`): lightest + (darkest - lightest) *
/// S(unlit / 2) with S(u) = u^c / (u^c + (1 - u)^c), c = contrast; strictly
/// increasing when darkest > lightest.
double toneOf(double unlit, const ToneOptions& options = {});

}  // namespace vfd
