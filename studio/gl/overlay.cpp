#include "gl/overlay.hpp"

#include <cmath>
#include <vector>

#include "vfd/render/field_picture.hpp"

namespace vfd::studio {

namespace {

ImU32 colourOf(const Rgb& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

ImVec2 toIm(const Vec2& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

SingularityType madeBy(ElementType t) {
  switch (t) {
    case ElementType::Source:
      return SingularityType::Source;
    case ElementType::Sink:
      return SingularityType::Sink;
    case ElementType::Saddle:
      return SingularityType::Saddle;
    case ElementType::CwCenter:
      return SingularityType::CwCenter;
    case ElementType::CcwCenter:
      return SingularityType::CcwCenter;
    case ElementType::Regular:
      break;
  }
  return SingularityType::Degenerate;
}

const ImU32 kRim = IM_COL32(20, 20, 20, 255);
const ImU32 kHalo = IM_COL32(255, 255, 255, 230);

void drawElement(ImDrawList& list, const PlaneView& view, const Element& e, bool selected) {
  const Vec2 at = view.project(e.at.head<2>());
  if (e.type == ElementType::Regular) {
    // Arrow along the vector (document y down, as the window), fixed length.
    Vec2 v = e.vector.head<2>();
    const double n = v.norm();
    v = n > 0 ? Vec2(v / n) : Vec2(1, 0);
    const Vec2 tip = at + 3.5 * kElementRadius * v, side(-v.y(), v.x());
    const ImU32 c = IM_COL32(90, 170, 255, 255);  // not a singularity colour
    if (selected) list.AddCircle(toIm(at), kElementRadius + 4, kHalo, 24, 2.0f);
    list.AddLine(toIm(at), toIm(tip), kRim, 5.0f);
    list.AddLine(toIm(at), toIm(tip), c, 2.5f);
    const ImVec2 a = toIm(tip), b = toIm(tip - 9.0 * v + 5.0 * side),
                 d = toIm(tip - 9.0 * v - 5.0 * side);
    list.AddTriangleFilled(a, b, d, c);
    list.AddTriangle(a, b, d, kRim, 1.5f);
    list.AddCircleFilled(toIm(at), 3.5f, c);
    return;
  }
  // Box turned by the rotation (ccw on screen: y down, so the angle's sine
  // flips), sides by the scale.
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  const Vec2 ax(c, -s), ay(s, c);
  const double sx = kElementRadius * std::sqrt(e.scale.x()),
               sy = kElementRadius * std::sqrt(e.scale.y());
  ImVec2 corners[4];
  const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int k = 0; k < 4; ++k) corners[k] = toIm(at + signs[k][0] * sx * ax + signs[k][1] * sy * ay);
  if (selected) list.AddPolyline(corners, 4, kHalo, ImDrawFlags_Closed, 6.0f);
  list.AddPolyline(corners, 4, kRim, ImDrawFlags_Closed, 4.0f);
  list.AddPolyline(corners, 4, colourOf(singularityColor(madeBy(e.type))), ImDrawFlags_Closed,
                   2.0f);
}

void drawPolyline(ImDrawList& list, const PlaneView& view, const std::vector<Vec3>& points,
                  ImU32 colour, float width) {
  std::vector<ImVec2> screen;
  screen.reserve(points.size());
  for (const Vec3& p : points) screen.push_back(toIm(view.project(p.head<2>())));
  if (screen.size() >= 2)
    list.AddPolyline(screen.data(), static_cast<int>(screen.size()), colour, ImDrawFlags_None,
                     width);
}

}  // namespace

void drawOverlay(ImDrawList& list, const PlaneView& view, const Design& design,
                 const Snapshot* snapshot, const OverlayOptions& options) {
  if (design.domain.kind == Domain::Kind::Mesh) return;
  const FieldTopology* topology =
      snapshot && snapshot->run ? &snapshot->run->report.topology : nullptr;
  if (topology && options.separatrices) {
    for (const PeriodicOrbit& o : topology->periodic_orbits)
      drawPolyline(list, view, o.points, colourOf(periodicOrbitColor()), 2.0f);
    for (const Separatrix& s : topology->separatrices)
      drawPolyline(list, view, s.points, colourOf(separatrixColor(s.kind)), 2.0f);
  }
  if (options.elements)
    for (std::size_t i = 0; i < design.elements.size(); ++i)
      drawElement(list, view, design.elements[i], static_cast<int>(i) == options.selected);
  if (topology && options.singularities) {
    for (const Singularity& s : topology->singularities) {
      const ImVec2 p = toIm(view.project(s.position.head<2>()));
      if (s.type == SingularityType::Saddle) {
        for (const Vec3& dir : {s.incoming, s.outgoing}) {
          Vec2 d = dir.head<2>();
          if (d.norm() == 0) continue;
          d = 11.0 * d.normalized();
          list.AddLine(ImVec2(p.x - d.x(), p.y - d.y()), ImVec2(p.x + d.x(), p.y + d.y()), kRim,
                       2.0f);
        }
      }
      list.AddCircleFilled(p, 6.0f, kRim, 20);
      list.AddCircleFilled(p, 4.8f, colourOf(singularityColor(s.type)), 20);
      if (s.type == SingularityType::RepellingFocus || s.type == SingularityType::AttractingFocus)
        list.AddCircleFilled(p, 2.0f, IM_COL32(255, 255, 255, 255), 12);
    }
  }
}

MeshOverlay meshOverlay(const Design& design, const Snapshot* snapshot,
                        const OverlayOptions& options) {
  MeshOverlay out;
  const FieldTopology* topology =
      snapshot && snapshot->run ? &snapshot->run->report.topology : nullptr;
  if (topology && options.separatrices) {
    for (const PeriodicOrbit& o : topology->periodic_orbits)
      out.lines.push_back({o.points, periodicOrbitColor(), 2.0f});
    for (const Separatrix& s : topology->separatrices)
      out.lines.push_back({s.points, separatrixColor(s.kind), 2.0f});
  }
  using Shape = MeshOverlay::Shape;
  if (options.elements)
    for (std::size_t i = 0; i < design.elements.size(); ++i) {
      const Element& e = design.elements[i];
      if (static_cast<int>(i) == options.selected)
        out.markers.push_back({e.at, Rgb{1.0f, 1.0f, 1.0f}, kElementRadius + 6.0f, Shape::Ring});
      if (e.type == ElementType::Regular)
        out.markers.push_back({e.at, Rgb{0.35f, 0.67f, 1.0f}, kElementRadius, Shape::Ring});
      else
        out.markers.push_back({e.at, singularityColor(madeBy(e.type)), kElementRadius, Shape::Box});
    }
  if (topology && options.singularities)
    for (const Singularity& s : topology->singularities) {
      out.markers.push_back({s.position, singularityColor(s.type), 6.0f, Shape::Disc});
      if (s.type == SingularityType::RepellingFocus || s.type == SingularityType::AttractingFocus)
        out.markers.push_back({s.position, Rgb{1.0f, 1.0f, 1.0f}, 2.4f, Shape::Disc});
    }
  return out;
}

void drawToolOverlay(ImDrawList& list, const ToolView& view, const ToolController& tools) {
  for (const Vec3& p : tools.picked()) {
    const auto at = view.pixelOf(p);
    if (!at) continue;
    const ImVec2 c = toIm(*at);
    list.AddCircle(c, 11.0f, kRim, 24, 4.0f);
    list.AddCircle(c, 11.0f, kHalo, 24, 2.0f);
  }
  if (const auto target = tools.moveTarget() ? view.pixelOf(*tools.moveTarget()) : std::nullopt) {
    const ImVec2 c = toIm(*target);
    list.AddCircle(c, 8.0f, kRim, 20, 4.0f);
    list.AddCircle(c, 8.0f, kHalo, 20, 2.0f);
  }
  const auto& lasso = tools.lasso();
  if (lasso.size() >= 2) {
    std::vector<ImVec2> screen;
    for (const Vec3& p : lasso)
      if (const auto at = view.pixelOf(p)) screen.push_back(toIm(*at));
    const ImDrawFlags flags = tools.lassoClosed() ? ImDrawFlags_Closed : ImDrawFlags_None;
    list.AddPolyline(screen.data(), static_cast<int>(screen.size()), kRim, flags, 4.0f);
    list.AddPolyline(screen.data(), static_cast<int>(screen.size()), IM_COL32(255, 200, 60, 255),
                     flags, 2.0f);
  }
}

}  // namespace vfd::studio
