#include "vfd/core/mesh/generators.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

Mesh makePlaneGrid(double width, double height, int nx, int ny) {
  if (!(width > 0) || !(height > 0) || nx < 1 || ny < 1)
    throw InvalidInputError("plane grid: size " + std::to_string(width) + " x " +
                            std::to_string(height) + " with " + std::to_string(nx) + " x " +
                            std::to_string(ny) + " cells is not positive");
  // Filled row by row in parallel (the values do not depend on the split).
  const int row = nx + 1;
  std::vector<Vec3> pos;
  reserveHuge(pos, static_cast<size_t>(row) * (ny + 1));
  pos.resize(static_cast<size_t>(row) * (ny + 1));
  std::vector<Eigen::Vector3i> tris;
  reserveHuge(tris, static_cast<size_t>(2) * nx * ny);
  tris.resize(static_cast<size_t>(2) * nx * ny);
  parallelChunks(
      ny + 1, 0,
      [&](long long jb, long long je, int) {
        for (int j = static_cast<int>(jb); j < je; ++j) {
          Vec3* p = pos.data() + static_cast<size_t>(j) * row;
          for (int i = 0; i <= nx; ++i) p[i] = Vec3(width * i / nx, height * j / ny, 0.0);
          if (j == ny) continue;
          Eigen::Vector3i* t = tris.data() + static_cast<size_t>(2) * j * nx;
          for (int i = 0; i < nx; ++i) {
            const int v00 = j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
            t[2 * i] = Eigen::Vector3i(v00, v01, v10);
            t[2 * i + 1] = Eigen::Vector3i(v10, v01, v11);
          }
        }
      },
      16);
  return Mesh(Mesh::GridTag{}, std::move(pos), std::move(tris), nx, ny, MeshBuildOptions{});
}

Eigen::Vector2i planeCells(double width, double height, int resolution) {
  const double longer = std::max(width, height);
  const int nx = std::max(1, static_cast<int>(std::lround(resolution * width / longer)));
  const int ny = std::max(1, static_cast<int>(std::lround(resolution * height / longer)));
  return {nx, ny};
}

}  // namespace vfd

namespace vfd {

namespace {

std::string num(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// Triangles of a grid of quads on vertex ids id(i, j), i in [0, nu) wrapping
// when wrap_u, j in [0, nv]; (i, j) -> (i+1, j) -> (i+1, j+1) is the
// orientation kept.
template <class Id>
std::vector<Eigen::Vector3i> quadStrip(int nu, int nv, bool wrap_u, bool wrap_v, Id id) {
  std::vector<Eigen::Vector3i> tris;
  const int cu = wrap_u ? nu : nu - 1, cv = wrap_v ? nv : nv - 1;
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      const int a = id(i, j), b = id((i + 1) % nu, j), c = id((i + 1) % nu, (j + 1) % nv),
                d = id(i, (j + 1) % nv);
      tris.emplace_back(a, b, c);
      tris.emplace_back(a, c, d);
    }
  return tris;
}

}  // namespace

Mesh makeIcosphere(double radius, int subdivisions) {
  if (!(radius > 0) || subdivisions < 0 || subdivisions > 8)
    throw InvalidInputError("icosphere: radius " + num(radius) + " and " +
                            std::to_string(subdivisions) +
                            " subdivisions (need radius > 0 and 0..8 subdivisions)");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> pos = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : pos) p = radius * p.normalized();
  for (auto& f : tris)  // outward: the normal points away from the centre
    if ((pos[f[1]] - pos[f[0]]).cross(pos[f[2]] - pos[f[0]]).dot(pos[f[0]]) < 0)
      std::swap(f[1], f[2]);
  // Midpoint subdivision, then the new vertices move out onto the sphere.
  for (int level = 0; level < subdivisions; ++level) {
    const std::size_t n = pos.size();
    SubdivisionResult r = subdivide(Mesh(std::move(pos), std::move(tris)), 1);
    pos = r.mesh.positions();
    tris = r.mesh.faces();
    for (std::size_t v = n; v < pos.size(); ++v) pos[v] = radius * pos[v].normalized();
  }
  return Mesh(std::move(pos), std::move(tris));
}

Mesh makeTorus(double major, double minor, int nu, int nv) {
  if (!(minor > 0) || !(major > minor) || nu < 3 || nv < 3)
    throw InvalidInputError("torus: radii " + num(major) + ", " + num(minor) + " with " +
                            std::to_string(nu) + " x " + std::to_string(nv) +
                            " segments (need 0 < minor < major, >= 3 segments)");
  std::vector<Vec3> pos;
  pos.reserve(static_cast<std::size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      const double rho = major + minor * std::cos(v);
      pos.emplace_back(rho * std::cos(u), rho * std::sin(u), minor * std::sin(v));
    }
  return Mesh(std::move(pos),
              quadStrip(nu, nv, true, true, [nu](int i, int j) { return j * nu + i; }));
}

Mesh makeOpenCylinder(double radius, double height, int nu, int nv) {
  if (!(radius > 0) || !(height > 0) || nu < 3 || nv < 1)
    throw InvalidInputError("open cylinder: radius " + num(radius) + ", height " + num(height) +
                            " with " + std::to_string(nu) + " x " + std::to_string(nv) +
                            " segments (need positive sizes, >= 3 around, >= 1 along)");
  std::vector<Vec3> pos;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * kPi * i / nu;
      pos.emplace_back(radius * std::cos(u), radius * std::sin(u), height * j / nv);
    }
  return Mesh(std::move(pos),
              quadStrip(nu, nv + 1, true, false, [nu](int i, int j) { return j * nu + i; }));
}

Mesh makeDiskWithHole(double inner, double outer, int n_rings, int n_sectors) {
  if (!(inner > 0) || !(outer > inner) || n_rings < 1 || n_sectors < 3)
    throw InvalidInputError("disk with hole: radii " + num(inner) + ", " + num(outer) + " with " +
                            std::to_string(n_rings) + " rings x " + std::to_string(n_sectors) +
                            " sectors (need 0 < inner < outer, >= 1 ring, >= 3 sectors)");
  std::vector<Vec3> pos;
  for (int j = 0; j <= n_rings; ++j)
    for (int i = 0; i < n_sectors; ++i) {
      const double u = 2 * kPi * i / n_sectors, r = inner + (outer - inner) * j / n_rings;
      pos.emplace_back(r * std::cos(u), r * std::sin(u), 0.0);
    }
  // Around (+u) then outwards gives -z, the plane-domain convention.
  return Mesh(std::move(pos), quadStrip(n_sectors, n_rings + 1, true, false,
                                        [n_sectors](int i, int j) { return j * n_sectors + i; }));
}

Mesh makeGenus2(int resolution) {
  if (resolution < 1 || resolution > 64)
    throw InvalidInputError("genus-2 surface: resolution " + std::to_string(resolution) +
                            " (need 1..64)");
  const int k = resolution, nx = 5 * k, ny = 3 * k, nz = k;
  auto filled = [&](int i, int j, int l) {
    if (i < 0 || j < 0 || l < 0 || i >= nx || j >= ny || l >= nz) return false;
    const bool hole_row = j >= k && j < 2 * k;
    return !(hole_row && ((i >= k && i < 2 * k) || (i >= 3 * k && i < 4 * k)));
  };
  // Boundary faces of the union of lattice cells, wound outwards.
  std::vector<Vec3> pos;
  std::vector<int> lattice_id(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1), -1);
  auto vertex = [&](const Eigen::Vector3i& q) {
    int& id = lattice_id[(static_cast<std::size_t>(q.z()) * (ny + 1) + q.y()) * (nx + 1) + q.x()];
    if (id < 0) {
      id = static_cast<int>(pos.size());
      pos.emplace_back((q.x() - 0.5 * nx) / k, (q.y() - 0.5 * ny) / k, (q.z() - 0.5 * nz) / k);
    }
    return id;
  };
  std::vector<Eigen::Vector3i> tris;
  for (int l = 0; l < nz; ++l)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!filled(i, j, l)) continue;
        const Eigen::Vector3i cell(i, j, l);
        for (int a = 0; a < 3; ++a)
          for (int s : {-1, 1}) {
            Eigen::Vector3i nb = cell;
            nb[a] += s;
            if (filled(nb.x(), nb.y(), nb.z())) continue;
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            int q[4];
            const int uv[4][2] = {
                {0, 0}, {1, 0}, {1, 1}, {0, 1}};  // ccw about +e_a (e_b x e_c = e_a)
            for (int corner = 0; corner < 4; ++corner) {
              Eigen::Vector3i p = cell;
              p[a] += s > 0 ? 1 : 0;
              p[b] += uv[corner][0];
              p[c] += uv[corner][1];
              q[corner] = vertex(p);
            }
            if (s < 0) std::swap(q[1], q[3]);
            tris.emplace_back(q[0], q[1], q[2]);
            tris.emplace_back(q[0], q[2], q[3]);
          }
      }
  // Taubin smoothing (lambda/mu) rounds the lattice corners without shrinking.
  std::vector<std::vector<int>> nbrs(pos.size());
  for (const auto& t : tris)
    for (int c = 0; c < 3; ++c) {
      nbrs[t[c]].push_back(t[(c + 1) % 3]);
      nbrs[t[c]].push_back(t[(c + 2) % 3]);
    }
  for (auto& nv : nbrs) {
    std::sort(nv.begin(), nv.end());
    nv.erase(std::unique(nv.begin(), nv.end()), nv.end());
  }
  std::vector<Vec3> moved(pos.size());
  for (int iter = 0; iter < 2 * (4 + k); ++iter) {
    const double factor = iter % 2 == 0 ? 0.5 : -0.53;
    for (std::size_t v = 0; v < pos.size(); ++v) {
      Vec3 mean = Vec3::Zero();
      for (int w : nbrs[v]) mean += pos[w];
      mean /= static_cast<double>(nbrs[v].size());
      moved[v] = pos[v] + factor * (mean - pos[v]);
    }
    pos.swap(moved);
  }
  return Mesh(std::move(pos), std::move(tris));
}

}  // namespace vfd
