#pragma once
// Simplifying traced polylines (separatrices, periodic orbits) for the report:
// the Ramer-Douglas-Peucker algorithm in 3D.
//
// Contract: the result is a subsequence of the input that keeps its first and
// last point, and every dropped point lies within `tolerance` (Euclidean
// distance) of the segment between the two kept points it falls between. So
// the written curve is within `tolerance` of every traced point. A closed
// polyline (first == last) keeps at least one point besides its ends, so it
// stays a loop. tolerance <= 0, or fewer than 3 points: the input unchanged.
#include <vector>

#include "vfd/core/utilities/types.hpp"

namespace vfd {

std::vector<Vec3> simplifyPolyline(const std::vector<Vec3>& points, double tolerance);

}  // namespace vfd
