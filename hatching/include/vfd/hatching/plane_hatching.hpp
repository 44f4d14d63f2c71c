#pragma once
// Pencil hatching of a planar field (a plane or photo domain) seen flat, in the
// document's orientation (x right, y down): the plane fills the picture,
// centred with its aspect kept (pixels beyond it, when the picture's aspect
// differs, are exactly the paper colour).
//
// Why not Hatcher with a camera: IBFV has no history where the flow enters the
// picture, so the inflow edges of a plane (the ones its field points inwards
// from) would show raw noise rather than streaks. The plane is hatched on a
// larger grid instead: its own cells, with the field's vertex values unchanged
// (the same bits), and a band of cells around it wide enough to hold a whole
// streak (plane_hatching.cpp), whose vertices take the value of the nearest
// vertex of the plane's border, so streaks run on straight past the edge; the
// picture is then the plane's part of that hatching.
#include <functional>
#include <memory>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/hatching/hatching.hpp"
#include "vfd/images/image.hpp"

namespace vfd {

/// The plane's pixels in a picture: x0 <= x < x1, y0 <= y < y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// A prepared flat hatching of a plane. `options.camera` is not used: the view
/// is the plane from above at the scale that fits it into width x height.
class PlaneHatcher {
 public:
  /// Throws InvalidInputError when the field's mesh is not a plane grid (a
  /// plane or photo domain, makePlaneGrid) or for the options Hatcher refuses.
  PlaneHatcher(const VectorField& field, const HatchOptions& options);
  ~PlaneHatcher();
  PlaneHatcher(const PlaneHatcher&) = delete;
  PlaneHatcher& operator=(const PlaneHatcher&) = delete;

  /// The still (Hatcher::still), width x height.
  Image still();
  /// Animated frames (Hatcher::frames), each width x height.
  void frames(int count, const std::function<void(int, const Image&)>& frame);
  /// Where the plane is in the picture (all of it when the aspects agree).
  PixelRect plane() const;
  /// The band of virtual cells around the plane, in pixels on each side.
  int margin() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// A picture size (width, height) for a plane of width x height document
/// units: `longer` pixels on its longer side, the other side in proportion
/// (rounded, at least 1).
Eigen::Vector2i planePictureSize(double width, double height, int longer);

}  // namespace vfd
