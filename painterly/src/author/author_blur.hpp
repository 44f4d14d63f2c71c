#pragma once
// Internal: the author reference's blurred reference images. His Gaussian
// divides the sigma it is given by 6, weights tap x by exp(-x^2 / (2 pi s^2))
// (so its true standard deviation is s*sqrt(pi)), has floor(8 s) taps (at
// least 3; an even count is one tap longer on the left), and is skipped when a
// 3-tap kernel's outer weight is below 0.01. Each pass skips the taps outside
// the image without renormalising (the border darkens) and truncates every
// channel to 8 bits. Sums run in double in tap order, as there, so the result
// matches his bit for bit.
#include <cstdint>
#include <vector>

namespace vfd::painterly::detail {

/// The normalised taps for sigma `s` (before the division by 6) and the index
/// of the centre tap; empty when the blur is skipped.
struct AuthorKernel {
  std::vector<double> taps;
  int center = 0;
};
AuthorKernel authorKernel(double sigma);

/// Blurs an interleaved 8-bit-valued RGB image (floats 0..255, integral,
/// width x height) with authorKernel(sigma) into `out` (floats or bytes: the
/// values are the same 8-bit integers), `tmp` (as many 8-bit samples) holding
/// the first pass; none of them may alias. `parallelFor(n, body(i))` runs body
/// over [0, n).
template <class T, class ParallelFor>
void authorBlur(const float* in, T* out, std::uint8_t* tmp, int width, int height, double sigma,
                ParallelFor&& parallelFor);

}  // namespace vfd::painterly::detail

#include "author_blur_impl.hpp"
