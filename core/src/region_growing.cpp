#include "vfd/core/region_growing.hpp"

#include <algorithm>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

Vec2 halfedgeFlux(const VectorField& field, int h) {
  const Mesh& m = field.mesh();
  const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h), c1 = (c + 1) % 3;
  const Vec2 d = m.cornerLocal(f, c1) - m.cornerLocal(f, c);
  // Faces are counter-clockwise about the normal: the inside is on the left
  // of every half-edge, so the outward normal is d turned clockwise.
  const Vec2 n = Vec2(d.y(), -d.x()).normalized();
  const Vec2 a = field.transported(f, c, 0.0);
  const Vec2 b = field.transported(f, c1, m.cornerAngle(f, c1));
  return {n.dot(a), n.dot(b)};
}

FlowRegionGrower::FlowRegionGrower(const VectorField& field)
    : FlowRegionGrower(field, FaceRegion()) {}

FlowRegionGrower::FlowRegionGrower(const VectorField& field, const FaceRegion& within)
    : mesh_(&field.mesh()) {
  const int nh = mesh_->numHalfedges();
  exit_.assign(nh, 0);
  if (!within.empty() && within.numMeshFaces() != mesh_->numFaces())
    throw InvalidInputError("region growing: region of " + std::to_string(within.numMeshFaces()) +
                            " faces for a mesh of " + std::to_string(mesh_->numFaces()));
  auto evaluate = [&](int h) {
    const Vec2 fl = halfedgeFlux(field, h);
    exit_[h] = static_cast<unsigned char>((std::max(fl.x(), fl.y()) > 0.0 ? kForward : 0) |
                                          (std::min(fl.x(), fl.y()) < 0.0 ? kBackward : 0));
  };
  if (within.empty()) {
    for (int h = 0; h < nh; ++h) evaluate(h);
  } else {
    for (int f : within.faces())
      for (int c = 0; c < 3; ++c) evaluate(3 * f + c);
  }
}

FaceRegion FlowRegionGrower::grow(const std::vector<int>& seeds, FlowDirection dir,
                                  const FaceRegion& allowed) const {
  const Mesh& m = *mesh_;
  const bool restricted = !allowed.empty();
  const unsigned char bit = dir == FlowDirection::Forward ? kForward : kBackward;
  std::vector<char> in(m.numFaces(), 0);
  std::vector<int> stack;
  for (int f : seeds) {
    if (f < 0 || f >= m.numFaces())
      throw InvalidInputError("region growing: seed face " + std::to_string(f) +
                              " is not in [0, " + std::to_string(m.numFaces()) + ")");
    if (!in[f]) {
      in[f] = 1;
      stack.push_back(f);
    }
  }
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int c = 0; c < 3; ++c) {
      const int h = 3 * f + c;
      if (!(exit_[h] & bit)) continue;
      const int g = m.adjacentFace(h);
      if (g < 0 || in[g] || (restricted && !allowed.contains(g))) continue;
      in[g] = 1;
      stack.push_back(g);
    }
  }
  return FaceRegion::fromMask(std::move(in));
}

}  // namespace vfd
