#include "vfd/core/mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrapAngle(double a) {
  // To (-pi, pi]; exact for values already in range.
  if (a > std::numbers::pi || a <= -std::numbers::pi) a = std::remainder(a, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

Frame frameFromNormal(const Vec3& n) {
  Frame fr;
  fr.n = n;
  const Vec3 a = std::abs(n.x()) > 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  fr.e1 = (a - a.dot(n) * n).normalized();
  fr.e2 = n.cross(fr.e1);
  return fr;
}

Mesh::Mesh(std::vector<Vec3> positions, std::vector<Eigen::Vector3i> triangles,
           const MeshBuildOptions& options)
    : positions_(std::move(positions)), faces_(std::move(triangles)) {
  const int n = numVertices();
  for (int f = 0; f < numFaces(); ++f) {
    const auto& t = faces_[f];
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= n)
        throw InvalidInputError("face " + std::to_string(f) + " has vertex index " +
                                std::to_string(t[c]) + " out of range [0, " + std::to_string(n) +
                                ")");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw InvalidInputError("face " + std::to_string(f) + " repeats a vertex");
  }
  for (int v = 0; v < n; ++v) {
    if (!positions_[v].allFinite())
      throw InvalidInputError("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  buildAdjacency();
  buildGeometry(options);
}

void Mesh::buildAdjacency() {
  const int n = numVertices();
  const int nh = numHalfedges();
  twin_.assign(nh, -1);
  edge_of_.assign(nh, -1);
  edge_halfedge_.clear();
  // Outgoing half-edges per vertex (CSR, in half-edge order); twins and
  // repeated directed edges are found by scanning these short lists.
  std::vector<int> out_start(n + 1, 0), out_list(nh);
  for (int h = 0; h < nh; ++h) ++out_start[tail(h) + 1];
  std::partial_sum(out_start.begin(), out_start.end(), out_start.begin());
  {
    std::vector<int> fill(out_start.begin(), out_start.end() - 1);
    for (int h = 0; h < nh; ++h) out_list[fill[tail(h)]++] = h;
  }
  for (int h = 0; h < nh; ++h) {
    const int a = tail(h), b = head(h);
    for (int k = out_start[a]; k < out_start[a + 1]; ++k) {
      const int other = out_list[k];
      if (other < h && head(other) == b)
        throw InvalidInputError("edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") is used in the same direction by faces " +
                                std::to_string(faceOf(other)) + " and " + std::to_string(faceOf(h)) +
                                " (non-manifold or inconsistently oriented)");
    }
    for (int k = out_start[b]; k < out_start[b + 1]; ++k)
      if (head(out_list[k]) == a) twin_[h] = out_list[k];
  }
  for (int h = 0; h < nh; ++h) {
    if (edge_of_[h] >= 0) continue;
    edge_of_[h] = static_cast<int>(edge_halfedge_.size());
    if (twin_[h] >= 0) edge_of_[twin_[h]] = edge_of_[h];
    edge_halfedge_.push_back(h);
  }
  num_edges_ = static_cast<int>(edge_halfedge_.size());

  // Vertex fans, counter-clockwise: h -> twin(prev(h)).
  outgoing_.assign(n, {});
  is_boundary_vertex_.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    const int begin = out_start[v], end = out_start[v + 1];
    if (begin == end) continue;  // isolated vertex: no fan
    int start = out_list[begin];
    int boundary_starts = 0;
    for (int k = begin; k < end; ++k) {
      const int h = out_list[k];
      if (twin_[h] < 0) {
        start = h;
        ++boundary_starts;
      }
    }
    if (boundary_starts > 1)
      throw InvalidInputError("vertex " + std::to_string(v) +
                              " is non-manifold (its faces form " +
                              std::to_string(boundary_starts) + " separate fans)");
    is_boundary_vertex_[v] = boundary_starts == 1;
    auto& fan = outgoing_[v];
    const std::size_t degree = static_cast<std::size_t>(end - begin);
    fan.reserve(degree);
    int h = start;
    do {
      fan.push_back(h);
      h = twin_[prev(h)];
    } while (h >= 0 && h != start && fan.size() <= degree);
    if (fan.size() != degree)
      throw InvalidInputError("vertex " + std::to_string(v) +
                              " is non-manifold (its faces form more than one fan)");
  }

  // Boundary loops.
  boundary_loops_.clear();
  std::vector<char> seen(nh, 0);
  for (int h = 0; h < nh; ++h) {
    if (twin_[h] >= 0 || seen[h]) continue;
    std::vector<int> loop;
    int g = h;
    while (!seen[g]) {
      seen[g] = 1;
      loop.push_back(tail(g));
      g = outgoing_[head(g)].front();
    }
    boundary_loops_.push_back(std::move(loop));
  }

  // Components over faces.
  std::vector<int> parent(numFaces());
  std::iota(parent.begin(), parent.end(), 0);
  for (int h = 0; h < nh; ++h) {
    if (twin_[h] < 0) continue;
    const int a = findRoot(parent, faceOf(h)), b = findRoot(parent, faceOf(twin_[h]));
    if (a != b) parent[a] = b;
  }
  face_component_.assign(numFaces(), -1);
  std::vector<int> id_of_root(numFaces(), -1);
  num_components_ = 0;
  for (int f = 0; f < numFaces(); ++f) {
    int& id = id_of_root[findRoot(parent, f)];
    if (id < 0) id = num_components_++;
    face_component_[f] = id;
  }
}

void Mesh::buildGeometry(const MeshBuildOptions& options) {
  const int n = numVertices(), m = numFaces();
  planar_ = n > 0;
  bbox_min_ = bbox_max_ = n > 0 ? positions_[0] : Vec3::Zero();
  for (const auto& p : positions_) {
    if (p.z() != 0.0) planar_ = false;
    bbox_min_ = bbox_min_.cwiseMin(p);
    bbox_max_ = bbox_max_.cwiseMax(p);
  }

  face_normals_.resize(m);
  face_areas_.resize(m);
  face_frames_.resize(m);
  corner_angles_.resize(3 * m);
  corner_local_.resize(3 * m);
  double edge_sum = 0;
  for (int f = 0; f < m; ++f) {
    const auto& t = faces_[f];
    const Vec3 cr = (positions_[t[1]] - positions_[t[0]]).cross(positions_[t[2]] - positions_[t[0]]);
    const double len = cr.norm();
    if (!(len > 0.0))
      throw InvalidInputError("face " + std::to_string(f) + " has zero area");
    face_normals_[f] = cr / len;
    face_areas_[f] = 0.5 * len;
    face_frames_[f] = frameFromNormal(face_normals_[f]);
    for (int c = 0; c < 3; ++c) {
      const Vec3 a = positions_[t[(c + 1) % 3]] - positions_[t[c]];
      const Vec3 b = positions_[t[(c + 2) % 3]] - positions_[t[c]];
      corner_angles_[3 * f + c] = std::atan2(a.cross(b).norm(), a.dot(b));
      corner_local_[3 * f + c] = face_frames_[f].toLocal(positions_[t[c]] - positions_[t[0]]);
      edge_sum += a.norm();
    }
  }
  mean_edge_length_ = m > 0 ? edge_sum / (3.0 * m) : 0.0;

  vertex_normals_.assign(n, Vec3::Zero());
  for (int f = 0; f < m; ++f)
    for (int c = 0; c < 3; ++c)
      vertex_normals_[faces_[f][c]] += corner_angles_[3 * f + c] * face_normals_[f];
  vertex_frames_.resize(n);
  total_angles_.assign(n, 0.0);
  angle_scale_.assign(n, 1.0);
  halfedge_angles_.assign(3 * m, 0.0);
  for (int v = 0; v < n; ++v) {
    const double len = vertex_normals_[v].norm();
    vertex_normals_[v] = len > 0 ? Vec3(vertex_normals_[v] / len) : Vec3(0, 0, 1);
    vertex_frames_[v] = frameFromNormal(vertex_normals_[v]);
    const auto& fan = outgoing_[v];
    double total = 0;
    for (int h : fan) total += corner_angles_[h];  // corner of tail(h) is h's corner
    total_angles_[v] = total;
    if (!isBoundaryVertex(v) && std::abs(total - kTwoPi) >= options.euclidean_tolerance)
      angle_scale_[v] = total / kTwoPi;

    const Frame& fr = vertex_frames_[v];
    bool flat = true;
    const double tol = options.flat_tolerance * std::max(mean_edge_length_, 1e-300);
    for (int h : fan)
      if (std::abs((positions_[head(h)] - positions_[v]).dot(fr.n)) > tol) flat = false;
    if (fan.empty()) continue;
    const Vec2 d0 = fr.toLocal(positions_[head(fan[0])] - positions_[v]);
    double phi = std::atan2(d0.y(), d0.x());
    for (size_t k = 0; k < fan.size(); ++k) {
      const int h = fan[k];
      if (flat && angle_scale_[v] == 1.0) {
        const Vec2 d = fr.toLocal(positions_[head(h)] - positions_[v]);
        halfedge_angles_[h] = std::atan2(d.y(), d.x());
      } else {
        halfedge_angles_[h] = wrapAngle(phi);
      }
      phi += corner_angles_[h] / angle_scale_[v];
    }
  }

  corner_transport_.resize(3 * m);
  corner_transport_cs_.resize(3 * m);
  for (int f = 0; f < m; ++f) {
    for (int c = 0; c < 3; ++c) {
      const int h = 3 * f + c;
      const Vec2 d = face_frames_[f].toLocal(positions_[head(h)] - positions_[tail(h)]);
      const double a = wrapAngle(std::atan2(d.y(), d.x()) - halfedge_angles_[h]);
      corner_transport_[h] = a;
      corner_transport_cs_[h] = a == 0.0 ? Vec2(1.0, 0.0) : Vec2(std::cos(a), std::sin(a));
    }
  }
}

double Mesh::gaussianCurvature(int v) const {
  return isBoundaryVertex(v) ? 0.0 : kTwoPi - total_angles_[v];
}

bool Mesh::isLinearFace(int f) const {
  const auto& t = faces_[f];
  return angle_scale_[t[0]] == 1.0 && angle_scale_[t[1]] == 1.0 && angle_scale_[t[2]] == 1.0;
}

Vec3 SurfacePoint::position(const Mesh& mesh) const {
  const auto& t = mesh.face(face);
  return bary[0] * mesh.position(t[0]) + bary[1] * mesh.position(t[1]) +
         bary[2] * mesh.position(t[2]);
}

Vec2 SurfacePoint::local(const Mesh& mesh) const {
  return bary[1] * mesh.cornerLocal(face, 1) + bary[2] * mesh.cornerLocal(face, 2);
}

}  // namespace vfd
