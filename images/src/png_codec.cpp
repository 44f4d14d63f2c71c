// PNG through libpng. Decoding applies the transformations OpenImageIO's PNG
// reader applies (png_set_expand, 16-bit samples in native byte order), so
// the samples are those OpenImageIO gave (tests/images/test_codec_parity.cpp).
//
// libpng reports errors by longjmp. Every function below that calls setjmp
// keeps only trivially destructible locals and calls only libpng and the
// (non-throwing) row callbacks between the setjmp and its return; C++ objects
// are made by the callers before or after.
#include <png.h>
#include <zlib.h>

#include <cmath>
#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

#include "codec.hpp"

namespace vfd::codec {

namespace {

/// State shared with libpng's callbacks (plain data only, see above).
struct ReadState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[200] = {};
};

void onError(png_structp png, png_const_charp text) {
  auto* message = static_cast<char*>(png_get_error_ptr(png));
  if (message[0] == '\0') std::snprintf(message, 200, "%s", text ? text : "");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // as OpenImageIO: warnings are not errors

void onRead(png_structp png, png_bytep out, png_size_t length) {
  auto* s = static_cast<ReadState*>(png_get_io_ptr(png));
  if (length > s->size - s->pos) {
    std::snprintf(s->message, sizeof s->message, "premature end of file");
    png_longjmp(png, 1);
  }
  std::memcpy(out, s->data + s->pos, length);
  s->pos += length;
}

/// Reads the header and sets up the transformations. 0 on success.
int readHeader(ReadState* s, Header* h, int* interlace) {
  if (setjmp(png_jmpbuf(s->png))) return 1;
  png_set_read_fn(s->png, s, onRead);
  png_read_info(s->png, s->info);
  png_set_expand(s->png);  // palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha
  if (png_get_bit_depth(s->png, s->info) == 16) png_set_swap(s->png);  // to native (little) endian
  png_set_interlace_handling(s->png);
  png_read_update_info(s->png, s->info);
  png_uint_32 width = 0, height = 0;
  int bits = 0, colorType = 0;
  png_get_IHDR(s->png, s->info, &width, &height, &bits, &colorType, interlace, nullptr, nullptr);
  h->width = width > 0x7fffffffu ? -1 : static_cast<int>(width);
  h->height = height > 0x7fffffffu ? -1 : static_cast<int>(height);
  h->bits = bits;
  h->channels = png_get_channels(s->png, s->info);
  // The encoding as OpenImageIO names it: an sRGB chunk, or a gAMA chunk whose
  // exponent rounds to 1.00 (linear); anything else is taken as sRGB.
  int intent = 0;
  double gamma = 0;
  h->encoding = Encoding::SRGB;
  if (!png_get_sRGB(s->png, s->info, &intent) && png_get_gAMA(s->png, s->info, &gamma) &&
      gamma > 0.0 && std::round(100.0f * static_cast<float>(1.0 / gamma)) / 100.0f == 1.0f)
    h->encoding = Encoding::Linear;
  return 0;
}

/// Decodes row by row (non-interlaced) into `row` and hands each to the sink,
/// then reads the chunks after the image data. 0 on success.
int readRows(ReadState* s, int height, png_bytep row, RowSink sink, void* context) {
  if (setjmp(png_jmpbuf(s->png))) return 1;
  for (int y = 0; y < height; ++y) {
    png_read_row(s->png, row, nullptr);
    sink(context, y, row);
  }
  png_read_end(s->png, nullptr);
  return 0;
}

/// Interlaced files: all passes into `rows`, then the sink. 0 on success.
int readInterlaced(ReadState* s, png_bytepp rows, int height, RowSink sink, void* context) {
  if (setjmp(png_jmpbuf(s->png))) return 1;
  png_read_image(s->png, rows);
  png_read_end(s->png, nullptr);
  for (int y = 0; y < height; ++y) sink(context, y, rows[y]);
  return 0;
}

class PngReadGuard {
 public:
  explicit PngReadGuard(ReadState& s) : s_(s) {
    s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, s.message, onError, onWarning);
    if (s.png) s.info = png_create_info_struct(s.png);
    if (!s.png || !s.info) throw DecodeError(true, "out of memory");
  }
  ~PngReadGuard() { png_destroy_read_struct(&s_.png, s_.info ? &s_.info : nullptr, nullptr); }
  PngReadGuard(const PngReadGuard&) = delete;
  PngReadGuard& operator=(const PngReadGuard&) = delete;

 private:
  ReadState& s_;
};

// ---------------------------------------------------------------- writing

struct WriteState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[200] = {};
};

int writeAll(WriteState* s, std::FILE* out, const Header* h, png_bytep row, RowSource source,
             void* context) {
  if (setjmp(png_jmpbuf(s->png))) return 1;
  png_init_io(s->png, out);  // libpng's fwrite callback fails with "Write Error"
  static constexpr int kColorType[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                       PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_IHDR(s->png, s->info, static_cast<png_uint_32>(h->width),
               static_cast<png_uint_32>(h->height), h->bits, kColorType[h->channels - 1],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (h->encoding == Encoding::Linear)
    png_set_gAMA(s->png, s->info, 1.0);
  else
    png_set_sRGB_gAMA_and_cHRM(s->png, s->info, PNG_sRGB_INTENT_PERCEPTUAL);
  // Paeth prediction with zlib's run-length strategy: on a 1280 x 850
  // painting about 25% faster than OpenImageIO's choice (no filter, zlib
  // level 6) for a file ~8% larger, and on a photo twice as fast for a file
  // ~40% smaller; libpng's adaptive filtering at level 6 is 3-4 times slower.
  png_set_filter(s->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_set_compression_strategy(s->png, Z_RLE);
  png_set_compression_level(s->png, 1);
  png_write_info(s->png, s->info);
  if (h->bits == 16) png_set_swap(s->png);  // our samples are native (little) endian
  for (int y = 0; y < h->height; ++y) {
    source(context, y, row);
    png_write_row(s->png, row);
  }
  png_write_end(s->png, nullptr);
  return 0;
}

}  // namespace

namespace {

/// Throws when a chunk other than IDAT declares more bytes than the file has left. libpng
/// allocates an ancillary chunk's declared length before reading it, and Debian's libpng sets
/// no limit on that (png_set_chunk_malloc_max does not reach tEXt), so a 10 KB file declaring a
/// 1.8 GB tEXt chunk made it allocate 1.8 GB (a fuzzing finding, now
/// tests/data/bad/images/huge_text_chunk.png). IDAT is streamed, and a short one is libpng's
/// usual "truncated" error, so the walk stops there when it is cut off.
void checkChunkLengths(const std::uint8_t* data, std::size_t size) {
  std::size_t pos = 8;  // after the signature
  while (size - pos >= 12) {
    const std::uint32_t length = (std::uint32_t{data[pos]} << 24) |
                                 (std::uint32_t{data[pos + 1]} << 16) |
                                 (std::uint32_t{data[pos + 2]} << 8) | data[pos + 3];
    const bool idat = std::memcmp(data + pos + 4, "IDAT", 4) == 0;
    if (length > size - pos - 12) {
      if (idat) return;
      throw DecodeError(true, "a " + std::string(reinterpret_cast<const char*>(data + pos + 4), 4) +
                                  " chunk declares " + std::to_string(length) +
                                  " bytes, the file has " + std::to_string(size - pos - 12) +
                                  " left");
    }
    if (std::memcmp(data + pos + 4, "IEND", 4) == 0) return;
    pos += 12 + std::size_t{length};
  }
}

}  // namespace

Header decodePng(const std::uint8_t* data, std::size_t size, const DecodeLimits& limits,
                 RowSink sink, void* context) {
  if (size > 8) checkChunkLengths(data, size);
  ReadState s;
  s.data = data;
  s.size = size;
  PngReadGuard guard(s);
  Header h;
  int interlace = 0;
  if (readHeader(&s, &h, &interlace) != 0) throw DecodeError(true, s.message);
  if (h.width <= 0 || h.height <= 0 || (h.bits != 8 && h.bits != 16) || h.channels < 1 ||
      h.channels > 4)
    throw DecodeError(true, "unexpected layout after expansion");
  const std::size_t samples = std::size_t(h.width) * h.height * h.channels;
  if (samples > limits.max_samples)
    throw DecodeError(true, "image too large (" + std::to_string(h.width) + " x " +
                                std::to_string(h.height) + " x " + std::to_string(h.channels) +
                                ")");
  if (!sink) return h;

  const std::size_t rowBytes = png_get_rowbytes(s.png, s.info);
  // zlib cannot expand data more than ~1032 times: a file too small to hold
  // the pixels it claims is damaged, and is refused before anything is made.
  if (double(h.height) * (1.0 + double(rowBytes)) > 1100.0 * double(size) + 65536.0)
    throw DecodeError(false, "its " + std::to_string(size) + " bytes cannot hold " +
                                 std::to_string(h.width) + " x " + std::to_string(h.height) +
                                 " pixels");
  int failed = 0;
  if (interlace == PNG_INTERLACE_NONE) {
    std::vector<png_byte> row(rowBytes);
    failed = readRows(&s, h.height, row.data(), sink, context);
  } else {
    std::vector<png_byte> image(rowBytes * h.height);
    std::vector<png_bytep> rows(h.height);
    for (int y = 0; y < h.height; ++y) rows[y] = image.data() + std::size_t(y) * rowBytes;
    failed = readInterlaced(&s, rows.data(), h.height, sink, context);
  }
  if (failed) throw DecodeError(false, s.message);
  return h;
}

void encodePng(std::FILE* out, const Header& header, RowSource source, void* context) {
  if (header.channels < 1 || header.channels > 4 || (header.bits != 8 && header.bits != 16))
    throw EncodeError("unsupported layout");
  std::vector<png_byte> row(std::size_t(header.width) * header.channels * (header.bits / 8));
  WriteState s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, s.message, onError, onWarning);
  if (s.png) s.info = png_create_info_struct(s.png);
  const int failed = s.png && s.info ? writeAll(&s, out, &header, row.data(), source, context) : -1;
  png_destroy_write_struct(&s.png, s.info ? &s.info : nullptr);
  if (failed < 0) throw EncodeError("out of memory");
  if (failed) throw EncodeError(s.message);
}

}  // namespace vfd::codec
