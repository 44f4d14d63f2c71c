#pragma once
// Rotations of a plane (a tangent frame, or the document's pixel plane with
// y flipped into a right-handed frame), the one way core builds them, and
// angle wrapping.
#include <numbers>

#include "vfd/core/utilities/types.hpp"

namespace vfd {

/// The circle's constants in radians, named once for all of vfd: a file's own
/// copy would clash with its neighbours' when a target compiles as one unit.
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Counter-clockwise rotation by `angle` (radians) in a right-handed frame:
/// [[cos, -sin], [sin, cos]], the R_theta of paper §5.1 (a flow rotated by it
/// keeps curl^2 + div^2 per face, Eq. 6).
Mat2 rotationMatrix(double angle);

/// The same rotation from its cosine and sine (c^2 + s^2 = 1), for callers
/// that hold them already (cached transports, a normalised direction).
inline Mat2 rotationMatrix(double c, double s) {
  Mat2 r;
  r << c, -s, s, c;
  return r;
}

/// Angle wrapped to (-pi, pi].
double wrapToPi(double a);

}  // namespace vfd
