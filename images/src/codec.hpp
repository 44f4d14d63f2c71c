#pragma once
// What the built-in codecs (PNG through libpng, JPEG through libjpeg-turbo)
// exchange with image_io.cpp: the header of a file, its integer samples row
// by row as the file stores them, and a typed failure that says whether the
// header or the pixel data was bad. Rows stream through callbacks so that no
// whole-image integer copy is ever made (first touches of memory are what a
// whole-process run pays most for). Internal to vfd_images.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "vfd/images/image.hpp"

namespace vfd::codec {

/// A file's layout after decoding (palette and low bit depths expanded to
/// 8 bits, transparency to an alpha channel), or an encoder's input.
struct Header {
  int width = 0;
  int height = 0;
  int channels = 0;  ///< 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  int bits = 8;      ///< 8 or 16
  Encoding encoding = Encoding::SRGB;
};

/// Receives decoded row y (0 first): width * channels samples, std::uint8_t
/// for 8 bits, std::uint16_t in native byte order for 16. Called from inside
/// the library's error handling: it must not throw.
using RowSink = void (*)(void* context, int y, const void* row);

/// Fills row y for an encoder (layout as for RowSink). Must not throw. The PNG
/// encoder calls it from several threads at once (for different rows, some
/// rows twice): it must only read shared state.
using RowSource = void (*)(void* context, int y, void* row);

/// Limits a decoder enforces before it decodes.
struct DecodeLimits {
  /// Most samples (width * height * channels) an image may have.
  std::size_t max_samples = std::size_t(1) << 30;
};

/// A file the decoder cannot read. `header` is true when the header itself is
/// bad (not a valid file), false when the damage is in the pixel data.
class DecodeError : public std::runtime_error {
 public:
  DecodeError(bool header, const std::string& what) : std::runtime_error(what), header_(header) {}
  bool header() const { return header_; }

 private:
  bool header_;
};

/// The encoder failed (the message is the library's or the system's).
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Decodes a PNG held in memory: returns its header and, unless `sink` is
/// null, passes every row to it. Throws DecodeError.
Header decodePng(const std::uint8_t* data, std::size_t size, const DecodeLimits& limits,
                 RowSink sink, void* context);

/// Writes a PNG of header.bits-bit samples to `out`, recording
/// header.encoding (an sRGB chunk, or gAMA 1.0 for linear): every row Paeth
/// filtered, zlib level 1 with run-length matching, compressed in bands of
/// rows (their number set by the height) on up to resolveThreads(0) workers
/// (utilities/parallel.hpp; `--threads` caps them). The file's bytes do not
/// depend on the worker count. Throws EncodeError.
void encodePng(std::FILE* out, const Header& header, RowSource source, void* context);

/// Decodes a baseline or progressive JPEG (grey, YCbCr/RGB, or CMYK/YCCK
/// converted to RGB) held in memory; as decodePng. Throws DecodeError.
Header decodeJpeg(const std::uint8_t* data, std::size_t size, const DecodeLimits& limits,
                  RowSink sink, void* context);

/// Writes a JFIF JPEG of 8-bit grey or RGB samples, quality 1-100, to `out`.
/// Throws EncodeError.
void encodeJpeg(std::FILE* out, const Header& header, int quality, RowSource source, void* context);

}  // namespace vfd::codec
