#include "vfd/render/display_field.hpp"

#include <cmath>
#include <vector>

namespace vfd {

VectorField displayField(const VectorField& field) {
  std::vector<Vec2> values(field.values());
  for (Vec2& v : values) {
    // hypot: the squares of values far below 1e-154 would underflow to 0.
    const double len = std::hypot(v.x(), v.y());
    if (len > 0) v /= len;
  }
  return VectorField(field.meshPtr(), std::move(values));
}

}  // namespace vfd
