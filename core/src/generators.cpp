#include "vfd/core/generators.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

Mesh makePlaneGrid(double width, double height, int nx, int ny) {
  if (!(width > 0) || !(height > 0) || nx < 1 || ny < 1)
    throw InvalidInputError("plane grid: size " + std::to_string(width) + " x " +
                            std::to_string(height) + " with " + std::to_string(nx) + " x " +
                            std::to_string(ny) + " cells is not positive");
  std::vector<Vec3> pos;
  pos.reserve(static_cast<size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      pos.emplace_back(width * i / nx, height * j / ny, 0.0);
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(static_cast<size_t>(2) * nx * ny);
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v00 = id(i, j), v10 = id(i + 1, j), v01 = id(i, j + 1), v11 = id(i + 1, j + 1);
      tris.emplace_back(v00, v01, v10);
      tris.emplace_back(v10, v01, v11);
    }
  return Mesh(std::move(pos), std::move(tris));
}

Eigen::Vector2i planeCells(double width, double height, int resolution) {
  const double longer = std::max(width, height);
  const int nx = std::max(1, static_cast<int>(std::lround(resolution * width / longer)));
  const int ny = std::max(1, static_cast<int>(std::lround(resolution * height / longer)));
  return {nx, ny};
}

}  // namespace vfd
