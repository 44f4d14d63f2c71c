#pragma once
// Test and domain meshes generated in code.
#include "vfd/core/mesh.hpp"

namespace vfd {

/// Planar grid covering [0, width] x [0, height] (z = 0) with nx x ny cells,
/// each split into two triangles, wound so the normal is -z (see mesh.hpp).
/// Throws InvalidInputError for non-positive sizes or cell counts.
Mesh makePlaneGrid(double width, double height, int nx, int ny);

/// Cell counts for a plane/image domain of the given size whose longer side
/// has `resolution` cells (the shorter side proportionally, at least 1).
Eigen::Vector2i planeCells(double width, double height, int resolution);

}  // namespace vfd
