#include "vfd/images/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "codec.hpp"
#include "image_io_internal.hpp"
#include "oiio_plugin.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/module_loader.hpp"
#include "vfd/core/utilities/thread_limit.hpp"
#include "vfd/images/colour.hpp"

namespace vfd {

namespace fs = std::filesystem;

namespace {

enum class Format { PNG, JPEG, TIFF, EXR };

struct FormatInfo {
  Format format;
  const char* label;  // for messages
  const char* name;   // ImageFileSpec::format (OpenImageIO's format_name())
};

constexpr FormatInfo kFormats[] = {
    {Format::PNG, "PNG", "png"},
    {Format::JPEG, "JPEG", "jpeg"},
    {Format::TIFF, "TIFF", "tiff"},
    {Format::EXR, "OpenEXR", "openexr"},
};

const FormatInfo& info(Format f) {
  return kFormats[static_cast<int>(f)];
}

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// The format implied by the extension; IoError when it is not supported.
Format formatOf(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".png") return Format::PNG;
  if (ext == ".jpg" || ext == ".jpeg") return Format::JPEG;
  if (ext == ".tif" || ext == ".tiff") return Format::TIFF;
  if (ext == ".exr") return Format::EXR;
  throw IoError(path.string() + ": unsupported image format " +
                (ext.empty() ? std::string("(no extension)") : "\"" + ext + "\"") +
                " (supported: .png, .jpg, .jpeg, .tif, .tiff, .exr)");
}

/// One line of detail from an OpenImageIO or codec error text: the first non-empty
/// line, without the file name OIIO likes to quote (the caller's message
/// already starts with it).
std::string failureDetail(std::string text, const fs::path& path) {
  for (const std::string& name :
       {"\"" + path.string() + "\"", path.string(), "\"" + path.filename().string() + "\"",
        path.filename().string()}) {
    if (name.size() <= 2) continue;
    for (size_t at; (at = text.find(name)) != std::string::npos;) text.erase(at, name.size());
  }
  const auto isJunk = [](unsigned char c) { return std::isspace(c) || c == ':' || c == '.'; };
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    // Drop what the removed name leaves behind: empty brackets, doubled
    // spaces, a dangling " for" and surrounding punctuation.
    for (const std::string junk : {"()", "[]", "\"\""})
      for (size_t at; (at = line.find(junk)) != std::string::npos;) line.erase(at, junk.size());
    for (size_t at; (at = line.find("  ")) != std::string::npos;) line.erase(at, 1);
    for (size_t at; (at = line.find(" .")) != std::string::npos;) line.erase(at, 1);
    while (!line.empty() && isJunk(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.size() >= 4 && line.compare(line.size() - 4, 4, " for") == 0)
      line.resize(line.size() - 4);
    const size_t first = line.find_first_not_of(" \t:.");
    if (first == std::string::npos) continue;
    line.erase(0, first);
    if (line.rfind("is ", 0) == 0) line.erase(0, 3);  // "<name> is not a ..." minus the name
    return line;
  }
  return "no detail given";
}

/// Fails with a clear message unless `path` names a non-empty regular file we
/// may read.
void checkReadableFile(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw IoError(path.string() + ": file not found");
  if (fs::is_directory(st)) throw IoError(path.string() + ": is a folder, not an image file");
  if (!fs::is_regular_file(st)) throw IoError(path.string() + ": not a regular file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw IoError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  if (fs::file_size(path, ec) == 0)
    throw InvalidInputError(path.string() + ": empty file (0 bytes)");
}

// ---------------------------------------------------------------- content

/// The format a file's first bytes announce; nullopt for anything else.
std::optional<Format> sniff(const std::uint8_t* d, std::size_t n) {
  const auto starts = [&](std::initializer_list<unsigned> sig) {
    if (n < sig.size()) return false;
    std::size_t i = 0;
    for (unsigned b : sig)
      if (d[i++] != b) return false;
    return true;
  };
  if (starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'})) return Format::PNG;
  if (starts({0xff, 0xd8, 0xff})) return Format::JPEG;
  if (starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42}) || starts({'I', 'I', 43, 0}) ||
      starts({'M', 'M', 0, 43}))
    return Format::TIFF;
  if (starts({0x76, 0x2f, 0x31, 0x01})) return Format::EXR;
  return std::nullopt;
}

/// OpenImageIO's name for a format we do not read, when the first bytes
/// announce one ("bmp", "gif", ...); empty otherwise.
std::string otherFormatName(const std::uint8_t* d, std::size_t n) {
  const std::string head(reinterpret_cast<const char*>(d), std::min<std::size_t>(n, 16));
  const auto starts = [&](const std::string& sig) { return head.compare(0, sig.size(), sig) == 0; };
  if (starts("BM")) return "bmp";
  if (starts("GIF87a") || starts("GIF89a")) return "gif";
  if (starts("RIFF") && head.size() >= 12 && head.compare(8, 4, "WEBP") == 0) return "webp";
  if (starts("#?RADIANCE") || starts("#?RGBE")) return "hdr";
  if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '7' &&
      std::isspace(static_cast<unsigned char>(head[2])))
    return "pnm";
  if (starts("8BPS")) return "psd";
  if (starts("SDPX") || starts("XPDS")) return "dpx";
  if (starts("DDS ")) return "dds";
  if (starts("SIMPLE  =")) return "fits";
  if (starts(std::string("\0\0\1\0", 4))) return "ico";
  if (starts(std::string("\x80\x2a\x5f\xd7", 4))) return "cineon";
  if (starts(std::string("\0\0\0\x0cjP  ", 8)) || starts("\xff\x4f\xff\x51")) return "jpeg2000";
  if (head.size() >= 12 && head.compare(4, 4, "ftyp") == 0) return "heif";
  return "";
}

/// The whole file (IoError when it cannot be read).
std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes;
  if (in) {
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) {
      bytes.resize(static_cast<std::size_t>(size));
      in.read(reinterpret_cast<char*>(bytes.data()), size);
      if (in.gcount() == size) return bytes;
    }
  }
  throw IoError(path.string() + ": cannot read (" + std::strerror(errno) + ")");
}

/// The first bytes of the file, enough to tell its format.
std::vector<std::uint8_t> readHead(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> head(16);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

// ---------------------------------------------------------------- TIFF and EXR

/// The OpenImageIO plugin, loaded on the first TIFF or EXR file, with its libraries' pools
/// capped by the process's thread limit (`--threads`, utilities/thread_limit.hpp).
const oiio_plugin::Api& oiio() {
  using Entry = const oiio_plugin::Api* (*)();
  static const oiio_plugin::Api* api =
      reinterpret_cast<Entry>(moduleSymbol("libvfd_images_oiio.so", "vfd_images_oiio_api"))();
  api->limit_threads(threadLimit());
  return *api;
}

BitDepth depthOf(oiio_plugin::SampleType t) {
  switch (t) {
    case oiio_plugin::SampleType::U8:
      return BitDepth::U8;
    case oiio_plugin::SampleType::U16:
      return BitDepth::U16;
    case oiio_plugin::SampleType::Half:
      return BitDepth::Half;
    default:
      return BitDepth::Float;
  }
}

Encoding encodingOf(const oiio_plugin::Header& h) {
  std::string cs = h.color_space;
  std::transform(cs.begin(), cs.end(), cs.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (cs == "linear" || cs == "scene_linear" || cs == "lin_srgb" || cs == "lin_rec709" ||
      cs == "gammacorrected1.0")
    return Encoding::Linear;
  if (cs == "srgb" || cs.rfind("gammacorrected", 0) == 0) return Encoding::SRGB;
  const BitDepth d = depthOf(h.type);
  return d == BitDepth::Half || d == BitDepth::Float ? Encoding::Linear : Encoding::SRGB;
}

/// Which file channels become the Image's channels, in order.
std::vector<int> channelMap(const oiio_plugin::Header& h, const fs::path& path) {
  const int n = h.channels;
  const auto nameOf = [&](int c) {
    return c < static_cast<int>(h.channel_names.size()) ? h.channel_names[c] : std::string();
  };
  int alpha = h.alpha_channel;
  if (alpha < 0 || alpha >= n) {
    alpha = -1;
    for (int c = 0; c < n; ++c)
      if (nameOf(c) == "A") alpha = c;
  }
  std::vector<int> colour;
  for (int c = 0; c < n; ++c)
    if (c != alpha) colour.push_back(c);
  std::vector<int> map;
  if (colour.size() >= 3) {
    // Prefer channels named R, G, B; otherwise the first three.
    int rgb[3] = {-1, -1, -1};
    for (int c : colour) {
      const std::string name = nameOf(c);
      if (name == "R") rgb[0] = c;
      if (name == "G") rgb[1] = c;
      if (name == "B") rgb[2] = c;
    }
    if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0) std::copy_n(colour.begin(), 3, rgb);
    map.assign(rgb, rgb + 3);
  } else if (colour.size() == 1) {
    map.push_back(colour[0]);
  } else if (colour.size() == 2 && alpha < 0 && n == 2) {
    return {0, 1};  // two unnamed channels: grey + alpha by convention
  } else {
    throw InvalidInputError(path.string() + ": unsupported channel layout (" + std::to_string(n) +
                            " channels; expected grey, grey+alpha, RGB or RGBA)");
  }
  if (alpha >= 0) map.push_back(alpha);
  return map;
}

/// Checks the size of an image about to be read (InvalidInputError).
void checkSize(const fs::path& path, long long width, long long height, long long depth,
               long long channels, std::size_t maxSamples = codec::DecodeLimits().max_samples) {
  if (width <= 0 || height <= 0 || depth <= 0)
    throw InvalidInputError(path.string() + ": image has zero size (" + std::to_string(width) +
                            " x " + std::to_string(height) + ")");
  if (depth != 1)
    throw InvalidInputError(path.string() + ": volume images (depth " + std::to_string(depth) +
                            ") are not supported");
  if (static_cast<double>(width) * height * channels > static_cast<double>(maxSamples))
    throw InvalidInputError(path.string() + ": image too large (" + std::to_string(width) + " x " +
                            std::to_string(height) + " x " + std::to_string(channels) + ")");
}

struct OpenedForeign {
  std::unique_ptr<oiio_plugin::Reader> reader;
  std::vector<int> map;
};

/// Opens a TIFF or EXR (by content) and validates its header.
OpenedForeign openForeign(const fs::path& path, Format expected) {
  std::string error;
  OpenedForeign in;
  in.reader = oiio().open(path.string(), error);
  if (!in.reader)
    throw InvalidInputError(path.string() + ": not a valid " + info(expected).label + " file (" +
                            failureDetail(error, path) + ")");
  const oiio_plugin::Header& h = in.reader->header();
  const auto known = std::find_if(std::begin(kFormats), std::end(kFormats),
                                  [&](const FormatInfo& f) { return h.format == f.name; });
  if (known == std::end(kFormats))
    throw InvalidInputError(path.string() + ": not a valid " + info(expected).label +
                            " file (its content is " + h.format + ")");
  checkSize(path, h.width, h.height, h.depth, h.channels);
  in.map = channelMap(h, path);
  return in;
}

Image readForeign(const fs::path& path, Format expected) {
  OpenedForeign in = openForeign(path, expected);
  const oiio_plugin::Header& h = in.reader->header();
  const size_t pixels = static_cast<size_t>(h.width) * h.height;
  const size_t count = pixels * h.channels;
  // 8- and 16-bit files are read as stored and scaled here as k / 255 and
  // k / 65535 (correctly rounded), the exact inverse of quantise() below;
  // everything else is converted to float by OpenImageIO.
  const bool asU8 = h.type == oiio_plugin::SampleType::U8;
  const bool asU16 = h.type == oiio_plugin::SampleType::U16;
  std::vector<float> all(count);
  std::vector<uint8_t> u8(asU8 ? count : 0);
  std::vector<uint16_t> u16(asU16 ? count : 0);
  void* buffer = asU8    ? static_cast<void*>(u8.data())
                 : asU16 ? static_cast<void*>(u16.data())
                         : static_cast<void*>(all.data());
  std::string error;
  if (!in.reader->read(asU8    ? oiio_plugin::SampleType::U8
                       : asU16 ? oiio_plugin::SampleType::U16
                               : oiio_plugin::SampleType::Float,
                       buffer, error))
    throw IoError(path.string() +
                  ": cannot read the pixel data, the file is truncated or damaged (" +
                  failureDetail(error, path) + ")");
  if (asU8) std::transform(u8.begin(), u8.end(), all.begin(), [](uint8_t v) { return v / 255.0f; });
  if (asU16)
    std::transform(u16.begin(), u16.end(), all.begin(), [](uint16_t v) { return v / 65535.0f; });
  const int channels = static_cast<int>(in.map.size());
  Image image(h.width, h.height, channels, encodingOf(h));
  for (size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < channels; ++c)
      image.pixels[p * channels + c] = all[p * h.channels + in.map[c]];
  return image;
}

// ---------------------------------------------------------------- PNG and JPEG

/// Converts decoded rows to floats, k / 255 and k / 65535 (correctly rounded:
/// the exact inverse of quantise() below), into an image whose pixel vector
/// has its capacity reserved and grows a row at a time: only decoded rows
/// are touched, so a damaged file claiming a huge size costs little.
struct FloatRows {
  Image* image;
  std::size_t row_samples;
  std::size_t total_samples;  // the whole image's, from the header
  int bits;
  float table[256];
};

void toFloatRow(void* context, int y, const void* row) {
  auto* s = static_cast<FloatRows*>(context);
  std::vector<float>& pixels = s->image->pixels;
  const std::size_t end = (std::size_t(y) + 1) * s->row_samples;
  // Growth past the initial reserve doubles, and stops exactly at the whole
  // image, so a complete image never holds more than it needs.
  if (end > pixels.capacity())
    pixels.reserve(std::min(s->total_samples, std::max(end, 2 * pixels.capacity())));
  pixels.resize(end);
  float* out = pixels.data() + std::size_t(y) * s->row_samples;
  if (s->bits == 8) {
    const auto* in = static_cast<const std::uint8_t*>(row);
    for (std::size_t i = 0; i < s->row_samples; ++i) out[i] = s->table[in[i]];
  } else {
    const auto* in = static_cast<const std::uint16_t*>(row);
    for (std::size_t i = 0; i < s->row_samples; ++i) out[i] = in[i] / 65535.0f;
  }
}

/// Decodes PNG or JPEG bytes (content `format`, extension `expected`) into
/// `image` (or only reads the header when image is null), mapping the codec's
/// failures to the documented errors.
codec::Header decodeBuiltin(Format format, Format expected, const std::uint8_t* data,
                            std::size_t size, const fs::path& path, Image* image,
                            const codec::DecodeLimits& limits) {
  const auto decode = [&](codec::RowSink sink, void* context) {
    return format == Format::PNG ? codec::decodePng(data, size, limits, sink, context)
                                 : codec::decodeJpeg(data, size, limits, sink, context);
  };
  codec::Header header;
  try {
    header = decode(nullptr, nullptr);
  } catch (const codec::DecodeError& e) {
    throw InvalidInputError(path.string() + ": not a valid " + info(expected).label + " file (" +
                            failureDetail(e.what(), path) + ")");
  }
  checkSize(path, header.width, header.height, 1, header.channels, limits.max_samples);
  if (!image) return header;
  *image = Image();
  image->width = header.width;
  image->height = header.height;
  image->channels = header.channels;
  image->encoding = header.encoding;
  const std::size_t total = std::size_t(header.width) * header.height * header.channels;
  // A PNG's size was checked against what zlib can expand (decodePng).
  image->pixels.reserve(format == Format::PNG ? total : images_detail::initialReserve(total, size));
  FloatRows rows{image, std::size_t(header.width) * header.channels, total, header.bits, {}};
  for (int v = 0; v < 256; ++v) rows.table[v] = v / 255.0f;
  try {
    decode(toFloatRow, &rows);
  } catch (const codec::DecodeError& e) {
    if (e.header())
      throw InvalidInputError(path.string() + ": not a valid " + info(expected).label + " file (" +
                              failureDetail(e.what(), path) + ")");
    throw IoError(path.string() +
                  ": cannot read the pixel data, the file is truncated or damaged (" +
                  failureDetail(e.what(), path) + ")");
  }
  if (image->pixels.size() != total)
    throw IoError(path.string() + ": cannot read the pixel data (rows missing)");
  return header;
}

/// What a file holds, by content, after the checks every read makes.
struct Source {
  Format expected;                // from the extension
  std::optional<Format> content;  // from the first bytes
};

Source inspect(const fs::path& path) {
  checkReadableFile(path);
  Source s{formatOf(path), std::nullopt};
  const std::vector<std::uint8_t> head = readHead(path);
  s.content = sniff(head.data(), head.size());
  if (!s.content) {
    const std::string other = otherFormatName(head.data(), head.size());
    throw InvalidInputError(path.string() + ": not a valid " + info(s.expected).label + " file (" +
                            (other.empty() ? std::string("no PNG, JPEG, TIFF or OpenEXR signature")
                                           : "its content is " + other) +
                            ")");
  }
  return s;
}

bool isBuiltin(Format f) {
  return f == Format::PNG || f == Format::JPEG;
}

/// Quantises [0, 1] samples to unsigned integers, rounding to nearest (half
/// away from zero, as std::lround, inline rather than a libm call per sample:
/// x - trunc(x) is exact for a float x >= 0).
template <typename T>
T quantiseSample(float v) {
  constexpr float kMax = static_cast<float>(std::numeric_limits<T>::max());
  if (!(v > 0.0f)) return T(0);  // also NaN
  if (v >= 1.0f) return static_cast<T>(kMax);
  const float x = v * kMax;
  const int t = static_cast<int>(x);
  return static_cast<T>(t + (x - static_cast<float>(t) >= 0.5f ? 1 : 0));
}

template <typename T>
std::vector<T> quantise(const std::vector<float>& samples) {
  std::vector<T> out(samples.size());
  std::transform(samples.begin(), samples.end(), out.begin(), quantiseSample<T>);
  return out;
}

/// quantise() a row at a time, for the built-in encoders.
struct QuantisedRows {
  const float* samples;
  std::size_t row_samples;
  int bits;
};

/// quantiseSample<std::uint8_t> of in[0, n), 16 samples at a time where
/// SSE2 is there (x86-64 always): max(v, 0) and min(v, 1) as maxps/minps keep
/// its NaN -> 0 and v >= 1 -> 255, and the rest is the same float arithmetic
/// (truncation, the fraction compared with 0.5), so the same bytes. GCC does
/// not vectorise the scalar form (its branches on NaN).
void quantiseRow8(const float* in, std::uint8_t* out, std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), scale = _mm_set1_ps(255.0f),
               half = _mm_set1_ps(0.5f);
  const auto four = [&](const float* p) {
    const __m128 v = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(p), zero), one);
    const __m128 x = _mm_mul_ps(v, scale);
    const __m128i t = _mm_cvttps_epi32(x);
    const __m128 up = _mm_cmpge_ps(_mm_sub_ps(x, _mm_cvtepi32_ps(t)), half);
    return _mm_sub_epi32(t, _mm_castps_si128(up));  // the mask is -1 where rounding up
  };
  for (; i + 16 <= n; i += 16) {
    const __m128i a = _mm_packs_epi32(four(in + i), four(in + i + 4));
    const __m128i b = _mm_packs_epi32(four(in + i + 8), four(in + i + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(a, b));
  }
#endif
  for (; i < n; ++i) out[i] = quantiseSample<std::uint8_t>(in[i]);
}

void quantiseRow(void* context, int y, void* row) {
  const auto* s = static_cast<const QuantisedRows*>(context);
  const float* in = s->samples + std::size_t(y) * s->row_samples;
  if (s->bits == 8) {
    quantiseRow8(in, static_cast<std::uint8_t*>(row), s->row_samples);
  } else {
    auto* out = static_cast<std::uint16_t*>(row);
    for (std::size_t i = 0; i < s->row_samples; ++i) out[i] = quantiseSample<std::uint16_t>(in[i]);
  }
}

bool formatSupports(Format f, BitDepth d) {
  switch (f) {
    case Format::PNG:
      return d == BitDepth::U8 || d == BitDepth::U16;
    case Format::JPEG:
      return d == BitDepth::U8;
    case Format::TIFF:
      return d == BitDepth::U8 || d == BitDepth::U16 || d == BitDepth::Float;
    case Format::EXR:
      return d == BitDepth::Half || d == BitDepth::Float;
  }
  return false;
}

const char* supportedDepths(Format f) {
  switch (f) {
    case Format::PNG:
      return "8-bit or 16-bit";
    case Format::JPEG:
      return "8-bit";
    case Format::TIFF:
      return "8-bit, 16-bit or float";
    case Format::EXR:
      return "half or float";
  }
  return "";
}

}  // namespace

const char* toString(BitDepth depth) {
  switch (depth) {
    case BitDepth::Auto:
      return "auto";
    case BitDepth::U8:
      return "8-bit";
    case BitDepth::U16:
      return "16-bit";
    case BitDepth::Half:
      return "half";
    case BitDepth::Float:
      return "float";
  }
  return "?";
}

namespace images_detail {

std::size_t initialReserve(std::size_t totalSamples, std::size_t fileBytes) {
  constexpr std::size_t kSamplesPerByte = 256;
  constexpr std::size_t kSmallImage = std::size_t(4) << 20;  // 4M samples, 16 MB
  const std::size_t plausible =
      fileBytes > (std::numeric_limits<std::size_t>::max() - kSmallImage) / kSamplesPerByte
          ? totalSamples
          : fileBytes * kSamplesPerByte + kSmallImage;
  return std::min(totalSamples, plausible);
}

Image decodeImage(const std::uint8_t* data, std::size_t size, const fs::path& name,
                  const codec::DecodeLimits& limits) {
  const Format expected = formatOf(name);
  if (size == 0) throw InvalidInputError(name.string() + ": empty file (0 bytes)");
  const std::optional<Format> content = sniff(data, size);
  if (!content || !isBuiltin(*content))
    throw InvalidInputError(name.string() + ": not a valid " + info(expected).label +
                            " file (not PNG or JPEG content)");
  Image image;
  decodeBuiltin(*content, expected, data, size, name, &image, limits);
  return image;
}

Image readWithOpenImageIO(const fs::path& path) {
  checkReadableFile(path);
  return readForeign(path, formatOf(path));
}

std::pair<int, int> openImageIoThreads() {
  std::pair<int, int> t{-2, -2};
  oiio().thread_settings(t.first, t.second);
  return t;
}

}  // namespace images_detail

ImageFileSpec readImageSpec(const fs::path& path) {
  const Source source = inspect(path);
  ImageFileSpec spec;
  if (isBuiltin(*source.content)) {
    const std::vector<std::uint8_t> bytes = readBytes(path);
    const codec::Header h = decodeBuiltin(*source.content, source.expected, bytes.data(),
                                          bytes.size(), path, nullptr, {});
    spec.width = h.width;
    spec.height = h.height;
    spec.channels = h.channels;
    spec.depth = h.bits == 16 ? BitDepth::U16 : BitDepth::U8;
    spec.encoding = h.encoding;
    spec.format = info(*source.content).name;
    return spec;
  }
  OpenedForeign in = openForeign(path, source.expected);
  const oiio_plugin::Header& h = in.reader->header();
  spec.width = h.width;
  spec.height = h.height;
  spec.channels = static_cast<int>(in.map.size());
  spec.depth = depthOf(h.type);
  spec.encoding = encodingOf(h);
  spec.format = h.format;
  return spec;
}

Image readImage(const fs::path& path, const ReadOptions& options) {
  if (options.channels < 0 || options.channels > 4)
    throw InvalidInputError(path.string() + ": cannot convert to " +
                            std::to_string(options.channels) + " channels (use 1-4, or 0 to keep)");
  const Source source = inspect(path);
  Image image;
  if (isBuiltin(*source.content)) {
    const std::vector<std::uint8_t> bytes = readBytes(path);
    decodeBuiltin(*source.content, source.expected, bytes.data(), bytes.size(), path, &image, {});
  } else {
    image = readForeign(path, source.expected);
  }
  if (options.channels != 0 && options.channels != image.channels)
    image = withChannels(image, options.channels);
  if (options.encoding && *options.encoding != image.encoding)
    image = withEncoding(image, *options.encoding);
  return image;
}

void writeImage(const fs::path& path, const Image& image, const WriteOptions& options) {
  const Format format = formatOf(path);
  const char* label = info(format).label;
  if (image.width <= 0 || image.height <= 0)
    throw InvalidInputError(path.string() + ": cannot write an empty image (" +
                            std::to_string(image.width) + " x " + std::to_string(image.height) +
                            ")");
  if (image.channels < 1 || image.channels > 4)
    throw InvalidInputError(path.string() + ": cannot write an image with " +
                            std::to_string(image.channels) + " channels (use 1-4)");
  const size_t expected = static_cast<size_t>(image.width) * image.height * image.channels;
  if (image.pixels.size() != expected)
    throw InvalidInputError(path.string() + ": image holds " + std::to_string(image.pixels.size()) +
                            " samples, expected " + std::to_string(expected) + " (" +
                            std::to_string(image.width) + " x " + std::to_string(image.height) +
                            " x " + std::to_string(image.channels) + ")");
  BitDepth depth = options.depth;
  if (depth == BitDepth::Auto) depth = format == Format::EXR ? BitDepth::Half : BitDepth::U8;
  if (!formatSupports(format, depth))
    throw InvalidInputError(path.string() + ": " + label + " cannot store " + toString(depth) +
                            " samples (use " + supportedDepths(format) + ")");
  if (format == Format::JPEG && hasAlpha(image))
    throw InvalidInputError(
        path.string() +
        ": JPEG cannot store an alpha channel (drop it with dropAlpha, or use PNG)");
  if (format == Format::JPEG && (options.jpeg_quality < 1 || options.jpeg_quality > 100))
    throw InvalidInputError(path.string() + ": JPEG quality " +
                            std::to_string(options.jpeg_quality) + " is outside 1..100");

  const bool isInteger = depth == BitDepth::U8 || depth == BitDepth::U16;
  const Encoding natural = isInteger ? Encoding::SRGB : Encoding::Linear;
  const Encoding encoding = options.encoding ? *options.encoding : natural;
  // Only PNG records a colour space (gAMA/sRGB chunks); OpenEXR is linear by
  // definition, and JPEG/TIFF readers take the samples for the natural one.
  if (encoding != natural && format != Format::PNG)
    throw InvalidInputError(path.string() + ": " + label + " cannot record " +
                            (encoding == Encoding::Linear ? "linear" : "sRGB") + " " +
                            toString(depth) + " samples (store " +
                            (natural == Encoding::Linear ? "linear" : "sRGB") + ", or use PNG)");
  const Image stored = image.encoding == encoding ? Image() : withEncoding(image, encoding);
  const std::vector<float>& samples = stored.empty() ? image.pixels : stored.pixels;

  // Integer files get samples quantised here (round to nearest, clamped);
  // half/float files get the floats and OpenImageIO narrows to half if asked.
  if (isBuiltin(format)) {
    codec::Header header;
    header.width = image.width;
    header.height = image.height;
    header.channels = image.channels;
    header.bits = depth == BitDepth::U16 ? 16 : 8;
    header.encoding = encoding;
    QuantisedRows rows{samples.data(), std::size_t(image.width) * image.channels, header.bits};
    writeAtomically(path, [&](const fs::path& tmp) {
      std::FILE* out = std::fopen(tmp.c_str(), "wb");
      if (!out) throw IoError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
      try {
        if (format == Format::PNG)
          codec::encodePng(out, header, quantiseRow, &rows);
        else
          codec::encodeJpeg(out, header, options.jpeg_quality, quantiseRow, &rows);
      } catch (const codec::EncodeError& e) {
        std::fclose(out);
        throw IoError(path.string() + ": cannot write (" + e.what() + ")");
      }
      if (std::fclose(out) != 0)
        throw IoError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    });
    return;
  }
  std::vector<uint8_t> u8;
  std::vector<uint16_t> u16;
  if (depth == BitDepth::U8) u8 = quantise<uint8_t>(samples);
  if (depth == BitDepth::U16) u16 = quantise<uint16_t>(samples);

  oiio_plugin::WriteRequest request;
  request.format = info(format).name;
  request.width = image.width;
  request.height = image.height;
  request.channels = image.channels;
  request.file_type = depth == BitDepth::U8     ? oiio_plugin::SampleType::U8
                      : depth == BitDepth::U16  ? oiio_plugin::SampleType::U16
                      : depth == BitDepth::Half ? oiio_plugin::SampleType::Half
                                                : oiio_plugin::SampleType::Float;
  request.memory_type = depth == BitDepth::U8    ? oiio_plugin::SampleType::U8
                        : depth == BitDepth::U16 ? oiio_plugin::SampleType::U16
                                                 : oiio_plugin::SampleType::Float;
  request.samples = depth == BitDepth::U8    ? static_cast<const void*>(u8.data())
                    : depth == BitDepth::U16 ? static_cast<const void*>(u16.data())
                                             : static_cast<const void*>(samples.data());
  request.linear = encoding == Encoding::Linear;
  request.zip = format == Format::EXR;
  const oiio_plugin::Api& api = oiio();
  writeAtomically(path, [&](const fs::path& tmp) {
    std::string error;
    if (!api.write(tmp.string(), request, error))
      throw IoError(path.string() + ": cannot write (" + failureDetail(error, tmp) + ")");
  });
}

}  // namespace vfd
