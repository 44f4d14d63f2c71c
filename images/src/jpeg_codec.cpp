// JPEG through libjpeg-turbo, in memory. Decoding uses libjpeg's defaults
// (islow DCT, fancy upsampling) and converts CMYK/YCCK to RGB as OpenImageIO's
// JPEG reader does, so the samples are those OpenImageIO gave. As there, any
// warning libjpeg emits (corrupt data, premature end of file) fails the read.
//
// libjpeg reports errors by longjmp (error_exit below). Every function that
// calls setjmp keeps only trivially destructible locals and calls only libjpeg
// between the setjmp and its return; C++ objects live in the callers.
// jpeglib.h needs size_t and FILE declared first.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <string>

#include "codec.hpp"

namespace vfd::codec {

namespace {

/// Progressive files may hold any number of scans, each pass over all the
/// coefficients: more than this many is refused (as TurboJPEG's scan limit).
constexpr int kMaxScans = 500;

struct ErrorManager {
  jpeg_error_mgr pub;  // first: libjpeg sees a jpeg_error_mgr*
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];  // the fatal error
  char warning[JMSG_LENGTH_MAX];  // the first warning
  bool warned;
};

void onErrorExit(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  if (err->message[0] == '\0') (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

/// Called by libjpeg's emit_message for the first warning (and for trace
/// messages, which are off): remember it, print nothing.
void onOutputMessage(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  if (!err->warned) (*cinfo->err->format_message)(cinfo, err->warning);
  err->warned = true;
}

void onProgress(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number > kMaxScans) {
    auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
    std::snprintf(err->message, sizeof err->message, "more than %d scans", kMaxScans);
    std::longjmp(err->jump, 1);
  }
}

struct JpegReadState {
  jpeg_decompress_struct cinfo;
  ErrorManager err;
  jpeg_progress_mgr progress;
  bool created;
  bool cmyk;
};

void initErrors(ErrorManager& err) {
  jpeg_std_error(&err.pub);
  err.pub.error_exit = onErrorExit;
  err.pub.output_message = onOutputMessage;
  err.message[0] = '\0';
  err.warning[0] = '\0';
  err.warned = false;
}

/// Reads the header (dimensions only). 0 on success.
int readHeader(JpegReadState* s, const std::uint8_t* data, std::size_t size) {
  if (setjmp(s->err.jump)) return 1;
  jpeg_create_decompress(&s->cinfo);
  s->created = true;
  s->progress.progress_monitor = onProgress;
  s->cinfo.progress = &s->progress;
  jpeg_mem_src(&s->cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&s->cinfo, TRUE);
  if (s->cinfo.jpeg_color_space == JCS_CMYK || s->cinfo.jpeg_color_space == JCS_YCCK) {
    s->cinfo.out_color_space = JCS_CMYK;  // YCCK -> CMYK here, CMYK -> RGB below
    s->cmyk = true;
  }
  return 0;
}

/// Starts decompression (a progressive file is read whole here). 0 on success.
int start(JpegReadState* s, long maxMemory) {
  if (setjmp(s->err.jump)) return 1;
  s->cinfo.mem->max_memory_to_use = maxMemory;
  jpeg_start_decompress(&s->cinfo);
  return 0;
}

/// Reads up to `count` scanlines into `rows`; sets *read. 0 on success.
int readLines(JpegReadState* s, JSAMPARRAY rows, JDIMENSION count, JDIMENSION* read) {
  if (setjmp(s->err.jump)) return 1;
  *read = jpeg_read_scanlines(&s->cinfo, rows, count);
  return 0;
}

class ReadGuard {
 public:
  explicit ReadGuard(JpegReadState& s) : s_(s) {}
  ~ReadGuard() {
    if (s_.created) jpeg_destroy_decompress(&s_.cinfo);
  }
  ReadGuard(const ReadGuard&) = delete;
  ReadGuard& operator=(const ReadGuard&) = delete;

 private:
  JpegReadState& s_;
};

/// OpenImageIO's CMYK -> RGB: the file stores inverted CMYK (Adobe), so
/// R = C * K with C = c / 255 in float, rounded to nearest.
void cmykToRgb(const std::uint8_t* cmyk, std::uint8_t* rgb, std::size_t pixels) {
  constexpr float kScale = 1.0f / 255.0f;
  for (std::size_t i = 0; i < pixels; ++i, cmyk += 4, rgb += 3) {
    const float k = cmyk[3] * kScale;
    for (int c = 0; c < 3; ++c) {
      const float v = (cmyk[c] * kScale) * k * 255.0f + 0.5f;
      rgb[c] = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f));
    }
  }
}

// ---------------------------------------------------------------- writing

struct JpegWriteState {
  jpeg_compress_struct cinfo;
  ErrorManager err;
  bool created;
};

int writeAll(JpegWriteState* s, std::FILE* out, const Header* h, int quality, JSAMPROW row,
             RowSource source, void* context) {
  if (setjmp(s->err.jump)) return 1;
  jpeg_create_compress(&s->cinfo);
  s->created = true;
  jpeg_stdio_dest(&s->cinfo, out);  // fails with "Output file write error"
  s->cinfo.image_width = static_cast<JDIMENSION>(h->width);
  s->cinfo.image_height = static_cast<JDIMENSION>(h->height);
  s->cinfo.input_components = h->channels;
  s->cinfo.in_color_space = h->channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&s->cinfo);  // JFIF, 4:2:0 chroma, density 1:1, as OpenImageIO wrote
  jpeg_set_quality(&s->cinfo, quality, TRUE);
  jpeg_start_compress(&s->cinfo, TRUE);
  while (s->cinfo.next_scanline < s->cinfo.image_height) {
    source(context, static_cast<int>(s->cinfo.next_scanline), row);
    jpeg_write_scanlines(&s->cinfo, &row, 1);
  }
  jpeg_finish_compress(&s->cinfo);
  return 0;
}

}  // namespace

Header decodeJpeg(const std::uint8_t* data, std::size_t size, const DecodeLimits& limits,
                  RowSink sink, void* context) {
  JpegReadState s{};
  s.cinfo.err = &s.err.pub;
  initErrors(s.err);
  ReadGuard guard(s);
  if (readHeader(&s, data, size) != 0) throw DecodeError(true, s.err.message);
  const int fileChannels = s.cmyk ? 3 : s.cinfo.num_components;
  const std::size_t samples = std::size_t(s.cinfo.image_width) * s.cinfo.image_height *
                              static_cast<std::size_t>(std::max(fileChannels, 1));
  if (samples > limits.max_samples)
    throw DecodeError(true, "image too large (" + std::to_string(s.cinfo.image_width) + " x " +
                                std::to_string(s.cinfo.image_height) + " x " +
                                std::to_string(fileChannels) + ")");
  // libjpeg's own buffers (a progressive file's coefficients: 2 bytes per
  // sample) stay within what the image itself may take.
  const long maxMemory = static_cast<long>(
      std::min<std::size_t>(limits.max_samples * 4 + (std::size_t(64) << 20), 0x7fffffffL));
  if (start(&s, maxMemory) != 0) throw DecodeError(true, s.err.message);
  Header h;
  h.width = static_cast<int>(s.cinfo.output_width);
  h.height = static_cast<int>(s.cinfo.output_height);
  h.channels = s.cmyk ? 3 : s.cinfo.output_components;
  h.bits = 8;
  h.encoding = Encoding::SRGB;
  // Two or four components without a colour space come out as stored; the
  // caller reads them as grey+alpha and RGBA, as OpenImageIO names them.
  if (h.channels < 1 || h.channels > 4)
    throw DecodeError(true,
                      "unsupported colour layout (" + std::to_string(h.channels) + " components)");
  if (s.cmyk && s.cinfo.output_components != 4)
    throw DecodeError(true, "CMYK file without four components");
  if (!sink) return h;

  const std::size_t readStride = std::size_t(h.width) * s.cinfo.output_components;
  const int batch = std::max(1, s.cinfo.rec_outbuf_height);
  std::vector<std::uint8_t> lines(readStride * batch);
  std::vector<std::uint8_t> rgb(s.cmyk ? std::size_t(h.width) * 3 : 0);
  std::vector<JSAMPROW> rows(batch);
  for (int r = 0; r < batch; ++r) rows[r] = lines.data() + r * readStride;
  while (s.cinfo.output_scanline < s.cinfo.output_height) {
    const int y = static_cast<int>(s.cinfo.output_scanline);
    JDIMENSION got = 0;
    if (readLines(&s, rows.data(), static_cast<JDIMENSION>(batch), &got) != 0)
      throw DecodeError(false, s.err.message);
    // As OpenImageIO, any warning (corrupt data, premature end) fails the
    // read; stopping at the first keeps a damaged file from costing more.
    if (s.err.warned) throw DecodeError(false, s.err.warning);
    if (got == 0) throw DecodeError(false, "no scanlines decoded");
    for (JDIMENSION r = 0; r < got; ++r) {
      if (s.cmyk) {
        cmykToRgb(rows[r], rgb.data(), h.width);
        sink(context, y + static_cast<int>(r), rgb.data());
      } else {
        sink(context, y + static_cast<int>(r), rows[r]);
      }
    }
  }
  if (s.err.warned) throw DecodeError(false, s.err.warning);
  return h;
}

void encodeJpeg(std::FILE* out, const Header& header, int quality, RowSource source,
                void* context) {
  if ((header.channels != 1 && header.channels != 3) || header.bits != 8)
    throw EncodeError("JPEG stores 8-bit grey or RGB only");
  std::vector<JSAMPLE> row(std::size_t(header.width) * header.channels);
  JpegWriteState s{};
  s.cinfo.err = &s.err.pub;
  initErrors(s.err);
  const int failed =
      writeAll(&s, out, &header, std::clamp(quality, 1, 100), row.data(), source, context);
  if (s.created) jpeg_destroy_compress(&s.cinfo);
  if (failed) throw EncodeError(s.err.message);
}

}  // namespace vfd::codec
