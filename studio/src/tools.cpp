#include "vfd/studio/tools.hpp"

#include <algorithm>
#include <cmath>

#include <utility>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

const char* toString(Tool tool) {
  switch (tool) {
    case Tool::Select:
      return "select";
    case Tool::Add:
      return "add";
    case Tool::Rotate:
      return "rotate";
    case Tool::Scale:
      return "scale";
    case Tool::Delete:
      return "delete";
    case Tool::Cancel:
      return "cancel";
    case Tool::MoveSingularity:
      return "move singularity";
    case Tool::Lasso:
      return "lasso";
  }
  return "?";
}

void ToolController::setTool(Tool tool) {
  // A gesture under way ends where it is (nothing more is dispatched).
  if (dragged_ >= 0) session_->endGesture();
  down_ = false;
  dragged_ = -1;
  tool_ = tool;
  picked_.clear();
  moving_.reset();
  move_target_.reset();
}

namespace {

/// The index of the point nearest `pixel` on the screen within `radius`
/// pixels that the view shows (the visibility test, a ray cast on a mesh,
/// only for the candidates in reach, nearest first), or -1.
int nearestShown(const std::vector<Vec3>& points, const Vec2& pixel, const ToolView& view,
                 double radius) {
  std::vector<std::pair<double, int>> near;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto p = view.pixelOf(points[i]);
    if (!p) continue;
    const double d = (*p - pixel).norm();
    if (d <= radius) near.emplace_back(d, static_cast<int>(i));
  }
  std::sort(near.begin(), near.end());
  for (const auto& [d, i] : near)
    if (view.visible(points[static_cast<std::size_t>(i)])) return i;
  return -1;
}

}  // namespace

int ToolController::pickElement(const Vec2& pixel, const ToolView& view, double radius) const {
  std::vector<Vec3> at;
  for (const Element& e : session_->design().elements) at.push_back(e.at);
  return nearestShown(at, pixel, view, radius);
}

std::optional<Vec3> ToolController::pickSingularity(const Vec2& pixel, const ToolView& view) const {
  const auto snapshot = session_->snapshot();
  if (!snapshot || !snapshot->run) return std::nullopt;
  std::vector<Vec3> at;
  for (const Singularity& s : snapshot->run->report.topology.singularities)
    at.push_back(s.position);
  const int k = nearestShown(at, pixel, view, kPickRadius);
  if (k < 0) return std::nullopt;
  return at[static_cast<std::size_t>(k)];
}

void ToolController::pointerDown(const Vec2& pixel, const ToolView& view) {
  down_ = true;
  start_pixel_ = pixel;
  dragged_ = -1;
  switch (tool_) {
    case Tool::Select:
    case Tool::Rotate:
    case Tool::Scale: {
      // Rotate and scale work from a distance (the angle and the ratio are
      // taken about the element): the nearest element within kHandleRadius.
      const int hit = pickElement(pixel, view, tool_ == Tool::Select ? kPickRadius : kHandleRadius);
      session_->selectElement(hit);
      if (hit < 0) return;
      dragged_ = hit;
      start_element_ = session_->design().elements[static_cast<std::size_t>(hit)];
      grab_offset_ = view.pixelOf(start_element_.at).value_or(pixel) - pixel;
      session_->beginGesture();
      return;
    }
    case Tool::MoveSingularity:
      moving_ = pickSingularity(pixel, view);
      move_target_.reset();
      return;
    case Tool::Lasso:
      clearLasso();
      lassoPoint(pixel, view);
      return;
    case Tool::Add:
    case Tool::Delete:
    case Tool::Cancel:
      return;
  }
}

void ToolController::pointerMove(const Vec2& pixel, const ToolView& view) {
  if (!down_) return;
  if (dragged_ >= 0) {
    Element e = start_element_;
    const Vec2 centre = view.pixelOf(start_element_.at).value_or(start_pixel_);
    if (tool_ == Tool::Select) {
      // The grabbed point follows the cursor (off a mesh's surface the
      // element stays where it was).
      const auto at = view.pick(pixel + grab_offset_);
      if (!at) return;
      e.at = *at;
    } else if (tool_ == Tool::Rotate) {
      // Counter-clockwise on screen is positive; the window's y points down.
      const Vec2 a = start_pixel_ - centre, b = pixel - centre;
      if (a.norm() < 1 || b.norm() < 1) return;
      const double turn = std::atan2(-(a.x() * b.y() - a.y() * b.x()), a.dot(b));
      e.rotation = std::remainder(start_element_.rotation + turn, 2 * M_PI);
    } else {  // Scale: the ratio of the distances from the element, both axes
      const double a = (start_pixel_ - centre).norm(), b = (pixel - centre).norm();
      if (a < 1) return;
      const double k = std::clamp(b / a, 0.05, 20.0);
      e.scale = (start_element_.scale * k).cwiseMax(Vec2(0.05, 0.05)).cwiseMin(Vec2(20, 20));
    }
    session_->dispatch(SetElement{dragged_, e});  // refused (off the plane): message shown
    return;
  }
  if (tool_ == Tool::MoveSingularity && moving_) {
    if (const auto target = view.pick(pixel)) move_target_ = *target;
    return;
  }
  if (tool_ == Tool::Lasso && !lasso_closed_ && !lasso_pixels_.empty() &&
      (pixel - lasso_pixels_.back()).norm() >= 2.0)
    lassoPoint(pixel, view);
}

void ToolController::pointerUp(const Vec2& pixel, const ToolView& view) {
  if (!down_) return;
  pointerMove(pixel, view);
  down_ = false;
  const bool moved = (pixel - start_pixel_).norm() > 3.0;
  if (dragged_ >= 0) {
    dragged_ = -1;
    session_->endGesture();
    return;
  }
  switch (tool_) {
    case Tool::Add: {
      const auto at = view.pick(pixel);
      if (!at) return;  // off the surface
      Element e;
      e.type = add_type_;
      e.at = *at;
      if (add_type_ == ElementType::Regular) e.vector = view.rightAt(*at);
      if (session_->dispatch(AddElement{e}))
        session_->selectElement(static_cast<int>(session_->design().elements.size()) - 1);
      return;
    }
    case Tool::Delete: {
      const int hit = pickElement(pixel, view, kPickRadius);
      if (hit >= 0) session_->dispatch(DeleteElement{hit});
      return;
    }
    case Tool::Cancel: {
      const auto hit = pickSingularity(pixel, view);
      if (!hit) {
        picked_.clear();
        return;
      }
      if (!picked_.empty() && (picked_[0] - *hit).norm() == 0.0) return;  // the same one again
      picked_.push_back(*hit);
      if (picked_.size() == 2) {
        Edit edit;
        edit.op = Edit::Op::Cancel;
        edit.singularities = picked_;
        picked_.clear();
        session_->propose(edit);
      }
      return;
    }
    case Tool::MoveSingularity: {
      if (moving_ && moved && move_target_) {
        Edit edit;
        edit.op = Edit::Op::Move;
        edit.singularities = {*moving_};
        edit.to = *move_target_;
        session_->propose(edit);
      }
      moving_.reset();
      move_target_.reset();
      return;
    }
    case Tool::Lasso: {
      try {
        region_ = view.lassoRegion(lasso_pixels_);
      } catch (const EditError&) {
        clearLasso();  // a click or a scribble: no region
        return;
      }
      // A plane's lasso is drawn as its simplified polygon.
      if (region_.kind == RegionSpec::Kind::Polygon) lasso_ = region_.polygon;
      lasso_closed_ = true;
      return;
    }
    case Tool::Select:
    case Tool::Rotate:
    case Tool::Scale:
      return;
  }
}

void ToolController::click(const Vec2& pixel, const ToolView& view) {
  pointerDown(pixel, view);
  pointerUp(pixel, view);
}

bool ToolController::cancelWithPartner() {
  if (tool_ != Tool::Cancel || picked_.size() != 1) return false;
  Edit edit;
  edit.op = Edit::Op::Cancel;
  edit.singularities = picked_;
  picked_.clear();
  return session_->propose(edit);
}

void ToolController::lassoPoint(const Vec2& pixel, const ToolView& view) {
  lasso_pixels_.push_back(pixel);
  if (const auto p = view.pick(pixel)) lasso_.push_back(*p);
}

void ToolController::clearLasso() {
  lasso_.clear();
  lasso_pixels_.clear();
  region_ = RegionSpec();
  lasso_closed_ = false;
}

RegionSpec ToolController::region() const {
  return lasso_closed_ ? region_ : RegionSpec();
}

bool ToolController::smoothRegion() {
  if (!lasso_closed_) return false;
  Edit edit;
  edit.op = Edit::Op::Smooth;
  edit.region = region();
  return session_->propose(edit);
}

bool ToolController::rotateRegion(double angle) {
  Edit edit;
  edit.op = Edit::Op::Rotate;
  edit.angle = angle;
  edit.region = region();
  return session_->propose(edit);
}

bool ToolController::reflectRegion(double axis) {
  Edit edit;
  edit.op = Edit::Op::Reflect;
  edit.axis = axis;
  edit.region = region();
  return session_->propose(edit);
}

}  // namespace vfd::studio
