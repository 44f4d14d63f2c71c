#include "vfd/core/document/singularity_roles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

int elementIndex(ElementType t) {
  switch (t) {
    case ElementType::Source:
    case ElementType::Sink:
    case ElementType::CwCenter:
    case ElementType::CcwCenter:
      return 1;
    case ElementType::Saddle:
      return -1;
    case ElementType::Regular:
      return 0;
  }
  return 0;
}

Vec3 onDomain(const Mesh& mesh, const Vec3& p) {
  if (mesh.isPlanar()) return Vec3(p.x(), p.y(), 0.0);
  return closestSurfacePoint(mesh, p).position(mesh);
}

// The element (of index +-1) whose expected position is nearest p, if within
// radius; else -1.
int nearestPlaced(const std::vector<PlacedElement>& placed, const Vec3& p, double radius) {
  int best = -1;
  double best_d = radius;
  for (int i = 0; i < static_cast<int>(placed.size()); ++i) {
    if (placed[i].index == 0) continue;
    const double d = (placed[i].position - p).norm();
    if (d <= best_d) best = i, best_d = d;
  }
  return best;
}

}  // namespace

std::vector<PlacedElement> placeElements(const Design& design, const Mesh& mesh) {
  std::vector<PlacedElement> out;
  for (size_t i = 0; i < design.elements.size(); ++i) {
    const Element& e = design.elements[i];
    out.push_back({onDomain(mesh, e.at), elementIndex(e.type), static_cast<int>(i)});
  }
  return out;
}

std::vector<PlacedElement> placeElements(const Design& design, const Mesh& mesh,
                                         const std::vector<SurfacePoint>& snapped) {
  if (snapped.size() != design.elements.size())
    throw InvalidInputError("place elements: " + std::to_string(snapped.size()) +
                            " surface points for " + std::to_string(design.elements.size()) +
                            " elements");
  if (mesh.isPlanar()) return placeElements(design, mesh);  // document points, not snapped ones
  std::vector<PlacedElement> out;
  for (size_t i = 0; i < design.elements.size(); ++i)
    out.push_back(
        {snapped[i].position(mesh), elementIndex(design.elements[i].type), static_cast<int>(i)});
  return out;
}

double defaultDesignedRadius(const Mesh& mesh, double decay) {
  const double r = std::max(3.0 * mesh.meanEdgeLength(), 0.03 * mesh.bboxDiagonal());
  return decay > 0 ? std::max(r, 0.3 / std::sqrt(decay)) : r;
}

std::vector<PlacedElement> followEdits(std::vector<PlacedElement> placed, const Design& design,
                                       const std::vector<EditRecord>& records, const Mesh& mesh,
                                       double radius) {
  const size_t n = std::min(design.edits.size(), records.size());
  for (size_t i = 0; i < n; ++i) {
    const Edit& edit = design.edits[i];
    if (!records[i].ok || edit.singularities.empty()) continue;
    if (edit.op == Edit::Op::Move) {
      const int k = nearestPlaced(placed, onDomain(mesh, edit.singularities[0]), radius);
      if (k >= 0) placed[k].position = onDomain(mesh, edit.to);
    } else if (edit.op == Edit::Op::Cancel) {
      std::vector<Vec3> gone;
      for (const Vec3& p : edit.singularities) gone.push_back(onDomain(mesh, p));
      if (records[i].partner) gone.push_back(*records[i].partner);
      for (const Vec3& p : gone) {
        const int k = nearestPlaced(placed, p, radius);
        if (k >= 0) placed.erase(placed.begin() + k);
      }
    }
  }
  return placed;
}

SingularityRoles classifySingularities(const Mesh& mesh,
                                       const std::vector<Singularity>& singularities,
                                       const std::vector<PlacedElement>& placed,
                                       const RoleOptions& options) {
  SingularityRoles r;
  r.designed_radius = options.designed_radius > 0 ? options.designed_radius
                                                  : defaultDesignedRadius(mesh, options.decay);
  const int ns = static_cast<int>(singularities.size());
  r.element.assign(ns, -1);
  std::vector<std::tuple<double, int, int>> pairs;  // distance, placed, singularity
  for (int e = 0; e < static_cast<int>(placed.size()); ++e) {
    if (placed[e].index == 0) continue;
    for (int s = 0; s < ns; ++s) {
      if (singularities[s].index != placed[e].index) continue;
      const double d = (singularities[s].position - placed[e].position).norm();
      if (d <= r.designed_radius) pairs.emplace_back(d, e, s);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used(placed.size(), 0);
  for (const auto& [d, e, s] : pairs) {
    if (used[e] || r.element[s] >= 0) continue;
    used[e] = 1;
    r.element[s] = placed[e].element;
    ++r.designed_count;
  }
  r.extra_count = ns - r.designed_count;
  if (mesh.boundaryLoops().empty()) {
    int designed_sum = 0;
    for (const PlacedElement& p : placed) designed_sum += p.index;
    r.forced_extra = std::abs(mesh.eulerCharacteristic() - designed_sum);
  }
  return r;
}

}  // namespace vfd
