#pragma once
// Silhouette and crease lines from G-buffer discontinuities: a covered pixel
// is on a line where a 4-neighbour is background (the outline), where a
// neighbour's surface lies farther by more than a share of the depth (an
// occluding contour; the line goes on the nearer side), or where the face
// normals of neighbouring pixels differ by more than the crease angle.
// Lines lie on covered pixels only, so the background stays blank paper.
#include <vector>

#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct FeatureLineOptions {
  /// Relative depth jump that makes an occluding contour.
  double depth_jump = 0.02;
  /// Dihedral angle (radians) above which an edge between faces is a crease.
  double crease_angle = 1.05;
  /// Line half-width in pixels (0.5 = one pixel wide).
  double radius = 0.5;
  /// Worker threads (0 = all cores); the lines do not depend on it.
  int threads = 1;
};

/// Line coverage per pixel in [0, 1], width x height row-major, 0 off the surface.
std::vector<float> featureLines(const GBuffer& g, const FeatureLineOptions& options = {});

}  // namespace vfd
