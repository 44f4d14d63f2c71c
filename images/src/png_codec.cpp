// PNG. Decoding goes through libpng and applies the transformations
// OpenImageIO's PNG reader applies (png_set_expand, 16-bit samples in native
// byte order), so the samples are those OpenImageIO gave
// (tests/images/test_codec_parity.cpp). Encoding is done here with zlib: the
// rows are filtered and compressed in bands on the process's workers (a
// deflate stream is sequential, but bands ended by a sync flush concatenate
// into one stream), which libpng's row-at-a-time writer cannot do.
//
// libpng reports errors by longjmp. Every function below that calls setjmp
// keeps only trivially destructible locals and calls only libpng and the
// (non-throwing) row callbacks between the setjmp and its return; C++ objects
// are made by the callers before or after.
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "codec.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "vfd/core/utilities/parallel.hpp"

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

/// The file as it is written: PNG chunks with their CRCs, to `out`; the first
/// failure is kept (and the rest skipped) for encodePng to report.
class ChunkWriter {
 public:
  explicit ChunkWriter(std::FILE* out) : out_(out) {}
  void bytes(const void* data, std::size_t n) {
    if (!failed_ && n > 0 && std::fwrite(data, 1, n, out_) != n) failed_ = true;
  }
  void chunk(const char type[4], const std::uint8_t* data, std::size_t n) {
    std::uint8_t head[8];
    put32(head, static_cast<std::uint32_t>(n));
    std::memcpy(head + 4, type, 4);
    uLong crc = crc32(0L, head + 4, 4);
    // crc32 takes at most UINT_MAX bytes a call.
    for (std::size_t at = 0; at < n;) {
      const std::size_t part = std::min<std::size_t>(n - at, 1u << 30);
      crc = crc32(crc, data + at, static_cast<uInt>(part));
      at += part;
    }
    std::uint8_t tail[4];
    put32(tail, static_cast<std::uint32_t>(crc));
    bytes(head, 8);
    bytes(data, n);
    bytes(tail, 4);
  }
  bool failed() const { return failed_; }
  static void put32(std::uint8_t* p, std::uint32_t v) {
    p[0] = static_cast<std::uint8_t>(v >> 24);
    p[1] = static_cast<std::uint8_t>(v >> 16);
    p[2] = static_cast<std::uint8_t>(v >> 8);
    p[3] = static_cast<std::uint8_t>(v);
  }

 private:
  std::FILE* out_;
  bool failed_ = false;
};

/// Paeth prediction (PNG filter type 4) of one row of `n` bytes, `bpp` bytes a
/// pixel, against the row above (`up`, all zeros for the first row).
void paethRow(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, int bpp,
              std::uint8_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
    const int b = up[i];
    const int c = i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
    const int p = b - c, q = a - c;  // the predictor's distances |pa|, |pb|, |pc|
    const int pa = std::abs(p), pb = std::abs(q), pc = std::abs(p + q);
    const int pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    out[i] = static_cast<std::uint8_t>(row[i] - pred);
  }
}

/// One band of rows [y0, y1) filtered and compressed as a piece of the
/// image's deflate stream: ended by a sync flush (byte-aligned, not final) or,
/// for the last band, by the final block. Its Adler-32 is of the filtered
/// bytes, for adler32_combine.
struct Band {
  // Sized to zlib's bound before compressing: a LargeArray leaves it
  // untouched, so only the pages the compressed bytes reach are faulted in.
  LargeArray<std::uint8_t> deflated;
  uLong adler = 1;
  std::size_t raw_bytes = 0;
  bool ok = false;
};

Band compressBand(const Header& h, RowSource source, void* context, int y0, int y1, bool last) {
  Band band;
  const std::size_t rowBytes = std::size_t(h.width) * h.channels * (h.bits / 8);
  const int bpp = h.channels * (h.bits / 8);
  std::vector<std::uint8_t> rows(2 * rowBytes, 0), filtered(1 + rowBytes);
  std::uint8_t* row = rows.data();
  std::uint8_t* up = rows.data() + rowBytes;
  // The row above the band (zeros above the first row).
  if (y0 > 0) source(context, y0 - 1, up);
  const auto toFileOrder = [&](std::uint8_t* r) {
    if (h.bits != 16) return;
    for (std::size_t i = 0; i + 1 < rowBytes; i += 2) std::swap(r[i], r[i + 1]);  // big endian
  };
  toFileOrder(up);
  z_stream z{};
  // Raw deflate: the zlib header and the whole image's Adler-32 are written
  // around the bands. Level 1 with run-length matching, as paethRow's output
  // is mostly small repeated differences.
  if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) return band;
  band.raw_bytes = std::size_t(y1 - y0) * (1 + rowBytes);
  band.deflated.resize(deflateBound(&z, static_cast<uLong>(band.raw_bytes)) + 64);
  z.next_out = band.deflated.data();
  z.avail_out = static_cast<uInt>(band.deflated.size());
  bool ok = true;
  for (int y = y0; y < y1 && ok; ++y) {
    source(context, y, row);
    toFileOrder(row);
    filtered[0] = 4;  // Paeth
    paethRow(row, up, rowBytes, bpp, filtered.data() + 1);
    band.adler = adler32(band.adler, filtered.data(), static_cast<uInt>(filtered.size()));
    z.next_in = filtered.data();
    z.avail_in = static_cast<uInt>(filtered.size());
    const int flush = y + 1 < y1 ? Z_NO_FLUSH : last ? Z_FINISH : Z_SYNC_FLUSH;
    const int r = deflate(&z, flush);
    ok = z.avail_in == 0 && (flush == Z_FINISH ? r == Z_STREAM_END : r == Z_OK);
    std::swap(row, up);
  }
  band.deflated.resize(band.deflated.size() - z.avail_out);
  deflateEnd(&z);
  band.ok = ok;
  return band;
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
  const Header& h = header;
  if (h.channels < 1 || h.channels > 4 || (h.bits != 8 && h.bits != 16) || h.width <= 0 ||
      h.height <= 0)
    throw EncodeError("unsupported layout");
  // Bands of at least kBandRows rows (each costs a flush and a fresh window),
  // at most kMaxBands, compressed on the workers: deflate is sequential within
  // a stream, but pieces ended by a sync flush concatenate into one valid
  // stream. The bands depend on the height alone, so the file's bytes do not
  // depend on the worker count.
  constexpr int kBandRows = 64, kMaxBands = 16;
  const int bands = std::clamp((h.height + kBandRows - 1) / kBandRows, 1, kMaxBands);
  std::vector<Band> parts(bands);
  parallelChunks(
      bands, 0,
      [&](long long b0, long long b1, int) {
        for (long long b = b0; b < b1; ++b) {
          const int y0 = static_cast<int>(h.height * b / bands);
          const int y1 = static_cast<int>(h.height * (b + 1) / bands);
          parts[b] = compressBand(h, source, context, y0, y1, b + 1 == bands);
        }
      },
      1);
  for (const Band& b : parts)
    if (!b.ok) throw EncodeError("zlib failed to compress the pixels");

  ChunkWriter w(out);
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  w.bytes(kSignature, 8);
  static constexpr std::uint8_t kColorType[] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  std::uint8_t ihdr[13];
  ChunkWriter::put32(ihdr, static_cast<std::uint32_t>(h.width));
  ChunkWriter::put32(ihdr + 4, static_cast<std::uint32_t>(h.height));
  ihdr[8] = static_cast<std::uint8_t>(h.bits);
  ihdr[9] = kColorType[h.channels - 1];
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, not interlaced
  w.chunk("IHDR", ihdr, 13);
  // The colour space as libpng's png_set_sRGB_gAMA_and_cHRM records it: gAMA
  // 1/2.2 and the sRGB primaries beside the sRGB chunk; linear is gAMA 1.0.
  std::uint8_t gama[4];
  ChunkWriter::put32(gama, h.encoding == Encoding::Linear ? 100000 : 45455);
  w.chunk("gAMA", gama, 4);
  if (h.encoding != Encoding::Linear) {
    static constexpr std::uint32_t kPrimaries[8] = {31270, 32900, 64000, 33000,
                                                    30000, 60000, 15000, 6000};
    std::uint8_t chrm[32];
    for (int i = 0; i < 8; ++i) ChunkWriter::put32(chrm + 4 * i, kPrimaries[i]);
    w.chunk("cHRM", chrm, 32);
    const std::uint8_t intent = 0;  // perceptual
    w.chunk("sRGB", &intent, 1);
  }
  // One zlib stream: its header (deflate, 32 KiB window, fastest level), the
  // bands, the Adler-32 of everything; in IDAT chunks of at most kIdatBytes.
  constexpr std::size_t kIdatBytes = std::size_t(1) << 20;
  std::vector<std::uint8_t> idat;
  idat.reserve(kIdatBytes);
  const auto add = [&](const std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      const std::size_t part = std::min(n, kIdatBytes - idat.size());
      idat.insert(idat.end(), p, p + part);
      p += part, n -= part;
      if (idat.size() == kIdatBytes) w.chunk("IDAT", idat.data(), idat.size()), idat.clear();
    }
  };
  static constexpr std::uint8_t kZlibHeader[2] = {0x78, 0x01};
  add(kZlibHeader, 2);
  uLong adler = parts[0].adler;
  for (int b = 0; b < bands; ++b) {
    add(parts[b].deflated.data(), parts[b].deflated.size());
    if (b > 0)
      adler = adler32_combine(adler, parts[b].adler, static_cast<z_off_t>(parts[b].raw_bytes));
  }
  std::uint8_t trailer[4];
  ChunkWriter::put32(trailer, static_cast<std::uint32_t>(adler));
  add(trailer, 4);
  if (!idat.empty()) w.chunk("IDAT", idat.data(), idat.size());
  w.chunk("IEND", nullptr, 0);
  if (w.failed()) throw EncodeError(std::string("Write Error (") + std::strerror(errno) + ")");
}

}  // namespace vfd::codec
