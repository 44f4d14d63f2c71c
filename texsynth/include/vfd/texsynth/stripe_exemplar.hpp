#pragma once
// A generated stripe exemplar (the paper's Fig. 2 / 22 kind of pattern), so
// the demo and the essential tests need no bundled GPL texture.
#include "vfd/images/image.hpp"

namespace vfd::texsynth {

struct StripeExemplarOptions {
  int width = 64;
  int height = 64;
  /// Stripe period in pixels; the stripes run along x (they vary along y).
  double period = 16;
  /// Fraction of the period that is dark.
  double duty = 0.5;
};

/// Grey stripes, smooth-edged (a clamped sinusoid), periodic in y when
/// height is a multiple of the period. Samples in [0, 1], sRGB.
Image stripeExemplar(const StripeExemplarOptions& options = {});

}  // namespace vfd::texsynth
