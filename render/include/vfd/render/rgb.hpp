#pragma once
// A straight (not premultiplied) RGB colour of the pictures, sRGB-encoded
// values in [0, 1].

namespace vfd {

struct Rgb {
  float r, g, b;
};

}  // namespace vfd
