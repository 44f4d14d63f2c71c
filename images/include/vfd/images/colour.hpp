#pragma once
// Colour encodings and channel layouts of an Image.
//
// sRGB <-> linear uses the exact piecewise transfer curve of IEC 61966-2-1
// (the sRGB standard), applied to the colour channels only: alpha (channel 1
// of a grey+alpha image, channel 3 of RGBA) is never changed. Negative
// samples are mapped by odd symmetry (f(-v) = -f(v)); samples above 1 follow
// the same curve, so float images keep their range.
#include "vfd/images/image.hpp"

namespace vfd {

/// sRGB-encoded value -> linear light (IEC 61966-2-1 decoding curve).
float srgbToLinear(float encoded);

/// Linear light -> sRGB-encoded value (IEC 61966-2-1 encoding curve).
float linearToSrgb(float linear);

/// True for grey+alpha and RGBA images.
inline bool hasAlpha(const Image& image) {
  return image.channels == 2 || image.channels == 4;
}

/// Number of colour (non-alpha) channels: 1 or 3.
inline int colourChannels(const Image& image) {
  return hasAlpha(image) ? image.channels - 1 : image.channels;
}

/// The image with its colour samples converted to `encoding` (a copy when it
/// already has that encoding). Throws InvalidInputError for a channel count
/// outside 1..4.
Image withEncoding(const Image& image, Encoding encoding);

/// withEncoding(image, Encoding::Linear).
inline Image toLinear(const Image& image) {
  return withEncoding(image, Encoding::Linear);
}

/// withEncoding(image, Encoding::SRGB).
inline Image toSrgb(const Image& image) {
  return withEncoding(image, Encoding::SRGB);
}

/// The image with `channels` channels (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA):
/// grey -> RGB replicates the grey value; RGB -> grey takes the Rec. 709 /
/// sRGB luminance 0.2126 R + 0.7152 G + 0.0722 B, computed in linear light
/// (sRGB images are decoded, weighted and re-encoded); an added alpha is 1, a
/// removed alpha is dropped. Throws InvalidInputError for counts outside 1..4.
Image withChannels(const Image& image, int channels);

/// The image without its alpha channel (a copy when it has none).
inline Image dropAlpha(const Image& image) {
  return withChannels(image, colourChannels(image));
}

}  // namespace vfd
