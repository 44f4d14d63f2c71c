#pragma once
// Closed-form test surfaces for the surface-field tests and benchmarks:
// icosphere, open cylinder, torus and a genus-2 surface, each with its exact
// geodesic distance where one is known.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "vfd/core/mesh.hpp"

namespace vfd::test {

/// Icosahedron subdivided `levels` times, vertices pushed onto the sphere of
/// radius `radius` (outward normals).
inline Mesh makeIcosphere(int levels, double radius = 1.0) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& q : p) q.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      const int id = static_cast<int>(p.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> g;
    g.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c = midpoint(tri[2], tri[0]);
      g.emplace_back(tri[0], a, c);
      g.emplace_back(tri[1], b, a);
      g.emplace_back(tri[2], c, b);
      g.emplace_back(a, b, c);
    }
    f = std::move(g);
  }
  for (auto& q : p) q *= radius;
  return Mesh(std::move(p), std::move(f));
}

/// Exact geodesic distance on the sphere of radius r between two points on it.
inline double sphereDistance(const Vec3& a, const Vec3& b, double r) {
  const Vec3 u = a.normalized(), v = b.normalized();
  return r * std::atan2(u.cross(v).norm(), u.dot(v));
}

/// Open cylinder of radius r around z, z in [0, height], with nu segments
/// around and nv along (outward normals).
inline Mesh makeCylinder(double r, double height, int nu, int nv) {
  std::vector<Vec3> p;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2.0 * std::numbers::pi * i / nu;
      p.emplace_back(r * std::cos(a), r * std::sin(a), height * j / nv);
    }
  std::vector<Eigen::Vector3i> f;
  auto id = [nu](int i, int j) { return j * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      f.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      f.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return Mesh(std::move(p), std::move(f));
}

/// Exact geodesic distance on the (unbounded) cylinder of radius r.
inline double cylinderDistance(const Vec3& a, const Vec3& b, double r) {
  double da = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
  da = std::remainder(da, 2.0 * std::numbers::pi);
  return std::hypot(r * da, b.z() - a.z());
}

/// Torus around z with major radius R, minor radius r, nu x nv segments.
inline Mesh makeTorus(double R, double r, int nu, int nv) {
  std::vector<Vec3> p;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2.0 * std::numbers::pi * i / nu, v = 2.0 * std::numbers::pi * j / nv;
      p.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                     r * std::sin(v));
    }
  std::vector<Eigen::Vector3i> f;
  auto id = [nu, nv](int i, int j) { return (j % nv) * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      f.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      f.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return Mesh(std::move(p), std::move(f));
}

}  // namespace vfd::test
