#include "vfd/texsynth/stripe_exemplar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::texsynth {

Image stripeExemplar(const StripeExemplarOptions& o) {
  if (o.width < 1 || o.height < 1 || !(o.period > 1))
    throw InvalidInputError("stripe exemplar: size must be positive and the period above 1");
  Image img(o.width, o.height, 1);
  // cos(phase) compared with the duty threshold, softened over ~1.5 pixels.
  const double threshold = std::cos(std::numbers::pi * o.duty);
  const double soft = 1.5 * 2 * std::numbers::pi / o.period;
  for (int y = 0; y < o.height; ++y) {
    const double c = std::cos(2 * std::numbers::pi * (y + 0.5) / o.period);
    const double v = std::clamp(0.5 + (threshold - c) / soft, 0.0, 1.0);
    for (int x = 0; x < o.width; ++x) img.at(x, y, 0) = static_cast<float>(0.1 + 0.8 * v);
  }
  return img;
}

}  // namespace vfd::texsynth
