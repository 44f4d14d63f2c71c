#include "vfd/painterly/paint.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>

#include "author/author_blur.hpp"
#include "author/java_color.hpp"
#include "author/java_random.hpp"
#include "author/stamp_brush.hpp"
#include "author/zbuffer_compositor.hpp"
#include "cpu_clones.hpp"
#include "paper_filters.hpp"
#include "random.hpp"
#include "raster.hpp"
#include "sequence_compositor.hpp"
#include "stroke_height.hpp"
#include "stroke_tracing.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "worker_pool.hpp"

namespace vfd::painterly {
using detail::CanvasView;
using detail::DirectionSampler;
using detail::RasterStroke;
using detail::Rng;
using detail::Segment;
using detail::WorkerPool;

const char* toString(Direction d) {
  switch (d) {
    case Direction::Field:
      return "field";
    case Direction::Gradient:
      return "gradient";
    case Direction::Blend:
      return "blend";
  }
  return "?";
}

Direction directionFromString(const std::string& name) {
  if (name == "field") return Direction::Field;
  if (name == "gradient") return Direction::Gradient;
  if (name == "blend") return Direction::Blend;
  throw InvalidInputError("unknown direction '" + name + "' (known: field, gradient, blend)");
}

namespace {

using Vec2f = Eigen::Vector2f;

// ---- colour -------------------------------------------------------------

void rgbToHsv(const float* rgb, float& h, float& s, float& v) {
  const float r = rgb[0], g = rgb[1], b = rgb[2];
  const float mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  v = mx;
  s = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    h = 0;
    return;
  }
  float hh;
  if (mx == r)
    hh = (g - b) / c;
  else if (mx == g)
    hh = 2 + (b - r) / c;
  else
    hh = 4 + (r - g) / c;
  hh /= 6;
  h = hh - std::floor(hh);
}

void hsvToRgb(float h, float s, float v, float* rgb) {
  const float hh = (h - std::floor(h)) * 6;
  const int i = std::min(5, static_cast<int>(hh));
  const float f = hh - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const float table[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  for (int k = 0; k < 3; ++k) rgb[k] = table[i][k];
}

/// The jittered colour (0-255) of a stroke whose reference colour is c.
std::array<float, 3> jitterColor(const std::array<float, 3>& c, const ColorJitter& j, Rng& rng) {
  float u[6];
  for (float& x : u) x = static_cast<float>(rng.uniform() - 0.5);
  float rgb[3] = {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f};
  if (j.hue > 0 || j.saturation > 0 || j.value > 0) {
    float h, s, v;
    rgbToHsv(rgb, h, s, v);
    h += static_cast<float>(j.hue) * u[0];
    s = std::clamp(s + static_cast<float>(j.saturation) * u[1], 0.0f, 1.0f);
    v = std::clamp(v + static_cast<float>(j.value) * u[2], 0.0f, 1.0f);
    hsvToRgb(h, s, v, rgb);
  }
  const double f[3] = {j.red, j.green, j.blue};
  std::array<float, 3> out;
  for (int k = 0; k < 3; ++k)
    out[k] = 255.0f * std::clamp(rgb[k] + static_cast<float>(f[k]) * u[3 + k], 0.0f, 1.0f);
  return out;
}

inline float dist3(const float* a, const float* b) {
  const float d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

/// A row of n RGB samples of the photo (0..1) on the painting's 0-255 scale,
/// rounded to 8-bit values with `eightBit`, into d (which may be s); true
/// when one falls outside 0..255. The conversion loop of paintInto, built for
/// AVX2 too.
VFD_CPU_CLONES bool photoRow(const float* s, float* d, int n, bool eightBit) {
  // One pointer when in place, so that the loops vectorise without a check
  // of overlap (which fails on equal pointers); no branch inside them.
  int outOfRange = 0;
  const auto convert = [&](const float* from, float* to) {
    if (eightBit) {
      for (int j = 0; j < n; ++j) {
        const float v = static_cast<float>(static_cast<int>(255.0f * from[j] + 0.5f));  // >= 0
        outOfRange += !((v >= 0.0f) & (v <= 255.0f));
        to[j] = v;
      }
    } else {
      for (int j = 0; j < n; ++j) {
        const float v = 255.0f * from[j];
        outOfRange += !((v >= 0.0f) & (v <= 255.0f));
        to[j] = v;
      }
    }
  };
  if (s == d)
    convert(d, d);
  else
    convert(s, d);
  return outOfRange != 0;
}

/// a where mask m is all ones, b where it is zero (bitwise: a loop of these
/// has no branches, so it vectorises; GCC keeps `touched ? a : b` a branch).
inline float pick(std::uint32_t m, float a, float b) {
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) |
                              (std::bit_cast<std::uint32_t>(b) & ~m));
}

/// A row of the layer's figures on the 8-bit canvas: dist[x] = dist3 of
/// photo pixel x and canvas pixel x (`bare` where no stroke touched it), and
/// the count of pixels not covered. The same float operations per pixel as
/// dist3 (the caller sums dist in order).
VFD_CPU_CLONES long long byteRowFigures(const float* photo, const std::uint8_t* canvas,
                                        const std::uint8_t* flags, const float* bare, int n,
                                        float* dist) {
  const float b0 = bare[0], b1 = bare[1], b2 = bare[2];
  long long uncovered = 0;
  for (int x = 0; x < n; ++x) {
    const std::uint32_t touched =
        0u - static_cast<std::uint32_t>((flags[x] & detail::kTouched) != 0);
    const float d0 = photo[3 * x] - pick(touched, canvas[3 * x], b0),
                d1 = photo[3 * x + 1] - pick(touched, canvas[3 * x + 1], b1),
                d2 = photo[3 * x + 2] - pick(touched, canvas[3 * x + 2], b2);
    dist[x] = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    uncovered += (flags[x] & detail::kCovered) == 0;
  }
  return uncovered;
}

/// A row of the 8-bit canvas as the painting's RGB (0..1; `bare` where no
/// stroke touched it).
VFD_CPU_CLONES void byteRowOut(const std::uint8_t* canvas, const std::uint8_t* flags,
                               const float* bare, int n, float* out) {
  for (int x = 0; x < n; ++x) {
    const std::uint32_t touched =
        0u - static_cast<std::uint32_t>((flags[x] & detail::kTouched) != 0);
    for (int k = 0; k < 3; ++k)
      out[3 * x + k] = std::clamp(pick(touched, canvas[3 * x + k], bare[k]) / 255.0f, 0.0f, 1.0f);
  }
}

/// The Sobel gradient of a reference's luminance (the paper's rule, through
/// paper_filters.hpp), in buffers reused from layer to layer (a 4K layer
/// would otherwise fault in ~175 MB afresh).
class LuminanceGradient {
 public:
  /// The gradient of `ref` (width x height pixels of 3 floats, 0-255), valid
  /// until the next call.
  const FieldGrid& operator()(const float* ref, int width, int height, WorkerPool& pool) {
    const size_t n = static_cast<size_t>(width) * height;
    if (lum_.size() != n) lum_.resize(n), gx_.resize(n), gy_.resize(n);
    paper_filters::api().luminance_gradient(ref, width, height, lum_.data(), gx_.data(), gy_.data(),
                                            pool.size());
    if (grid_.width != width || grid_.height != height) grid_ = FieldGrid(width, height);
    pool.run(height, [&](int y) {
      const float* px = gx_.data() + static_cast<size_t>(y) * width;
      const float* py = gy_.data() + static_cast<size_t>(y) * width;
      for (int x = 0; x < width; ++x) grid_.at(x, y) = Vec2f(px[x], py[x]);
    });
    return grid_;
  }

 private:
  LargeArray<float> lum_, gx_, gy_;
  FieldGrid grid_;
};

// ---- strokes ------------------------------------------------------------

/// Strokes of a chunk of cells, in cell order.
struct ChunkStrokes {
  LargeArray<RasterStroke> strokes;
  LargeArray<int> point_begin;  // per stroke, into points (end = next begin)
  LargeArray<Vec2f> points;     // control points, continuous coordinates
  std::vector<Segment> segments;
  // Reference rules: the column-major cell index of each stroke (its z), and
  // the stamps of each stroke (stamped brush).
  LargeArray<std::int32_t> z_index;
  LargeArray<detail::StampStrokeView> stamp_views;  // into the layer's arenas
  detail::StampWriters stamp_writers;               // set while the chunk makes strokes
  // Scratch.
  std::vector<Eigen::Vector2d> author_points, limit, limit_scratch;
  std::vector<detail::Stamp> stamps;
  detail::StampScratch stamp_scratch;
  // The author filter's memory (carried from stroke to stroke).
  Vec2f memory_f = Vec2f::Zero();
  Eigen::Vector2d memory_d = Eigen::Vector2d::Zero();
  void clear() {
    strokes.clear();
    point_begin.clear();
    points.clear();
    segments.clear();
    z_index.clear();
    stamp_views.clear();
    memory_f = Vec2f::Zero();
    memory_d = Eigen::Vector2d::Zero();
  }
};

struct LayerContext {
  int width = 0, height = 0;
  float radius = 0;  // brush radius R
  int g = 1;
  int ncx = 0, ncy = 0;  // cells (grid points) across and down
  const PaintStyle* style = nullptr;
  detail::RgbPixels ref;
  detail::RgbPixels canvas;  // before the layer
  const std::uint8_t* flags = nullptr;
  const DirectionSampler* dir = nullptr;
  std::uint64_t seed = 0;
  int layer = 0;
  ReferenceRules rules;
  detail::TraceInput trace;
};

/// Hertzmann's makeSplineStroke from pixel (x0, y0) under the layer's rules.
/// cellId (row-major) seeds the jitter; z_index (column-major) picks the z.
void makeStroke(const LayerContext& L, int x0, int y0, std::uint64_t cellId, std::int32_t z_index,
                ChunkStrokes& out) {
  const ReferenceRules& rules = L.rules;
  float refp[3];
  L.ref.load(static_cast<size_t>(y0) * L.width + x0, refp);
  const std::array<float, 3> color{refp[0], refp[1], refp[2]};
  const size_t first = out.points.size();
  out.point_begin.push_back(static_cast<int>(first));
  if (!rules.tracing) {
    detail::tracePaper(L.trace, x0, y0, color, out.memory_f, out.points);
    if (rules.brush) {
      out.author_points.clear();
      for (size_t i = first; i < out.points.size(); ++i)
        out.author_points.emplace_back(out.points[i].x() - 0.5, out.points[i].y() - 0.5);
    }
  } else {
    out.author_points.clear();
    detail::traceAuthor(L.trace, x0, y0, out.memory_d, out.author_points);
    for (const auto& c : out.author_points)
      out.points.emplace_back(static_cast<float>(c.x() + 0.5), static_cast<float>(c.y() + 0.5));
  }
  RasterStroke s;
  s.radius = L.radius;
  s.color = color;
  const ColorJitter& jitter = L.style->jitter;
  if (!rules.color) {
    if (jitter.any()) {
      Rng rng(L.seed, static_cast<std::uint64_t>(L.layer), cellId);
      s.color = jitterColor(color, jitter, rng);
    }
  } else {
    detail::JitterDraws u;
    if (jitter.any()) {
      Rng rng(L.seed, static_cast<std::uint64_t>(L.layer), cellId);
      for (double& v : u.hsv) v = rng.uniform();
      for (double& v : u.rgb) v = rng.uniform();
    }
    const double hsv[3] = {jitter.hue, jitter.saturation, jitter.value};
    const double rgb[3] = {jitter.red, jitter.green, jitter.blue};
    const std::array<int, 3> c = detail::authorStrokeColor(
        {static_cast<int>(color[0]), static_cast<int>(color[1]), static_cast<int>(color[2])}, hsv,
        rgb, u);
    s.color = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
  }
  if (!rules.brush) {
    s.seg_begin = static_cast<int>(out.segments.size());
    detail::appendSpline(out.points.data() + first, static_cast<int>(out.points.size() - first),
                         out.segments);
    s.seg_end = static_cast<int>(out.segments.size());
  } else {
    detail::authorLimitCurve(out.author_points.data(), static_cast<int>(out.author_points.size()),
                             out.limit, out.limit_scratch);
    out.stamp_views.push_back(detail::curveStampRows(
        out.limit.data(), static_cast<int>(out.limit.size()), out.stamps, out.stamp_scratch,
        std::max(1, static_cast<int>(std::lround(L.radius))), out.stamp_writers));
  }
  out.z_index.push_back(z_index);
  out.strokes.push_back(s);
}

/// The paper's cell (cx, cy): g x g pixels from (cx*g, cy*g), one stroke when
/// its summed error exceeds T*(cell area), started at its largest-error pixel
/// (row-major); a cell with bare pixels gets one from the bare pixel nearest
/// its centre, or, with the author's start rule, counts them as
/// kAuthorBareError.
void strokeOfPaperCell(const LayerContext& L, int cx, int cy, ChunkStrokes& out) {
  const int g = L.g;
  const int xa = cx * g, xb = std::min(L.width, xa + g);
  const int ya = cy * g, yb = std::min(L.height, ya + g);
  const bool authorStart = L.rules.start;
  const float bareError = static_cast<float>(detail::kAuthorBareError);
  const float ccx = 0.5f * (xa + xb), ccy = 0.5f * (ya + yb);
  double sum = 0;
  float best = -1;
  int bx = xa, by = ya;
  float bestBare = std::numeric_limits<float>::max();
  int ux = -1, uy = -1;  // unpainted pixel nearest the centre
  for (int y = ya; y < yb; ++y) {
    const size_t row = static_cast<size_t>(y) * L.width;
    for (int x = xa; x < xb; ++x) {
      float e;
      if (!(L.flags[row + x] & detail::kTouched)) {
        if (!authorStart) {
          const float dx = x + 0.5f - ccx, dy = y + 0.5f - ccy, d2 = dx * dx + dy * dy;
          if (d2 < bestBare) bestBare = d2, ux = x, uy = y;
          continue;
        }
        e = bareError;
      } else {
        float r[3], c[3];
        L.ref.load(row + x, r);
        L.canvas.load(row + x, c);
        e = dist3(r, c);
      }
      sum += e;
      if (e > best) best = e, bx = x, by = y;
    }
  }
  const double area = static_cast<double>(xb - xa) * (yb - ya);
  const std::uint64_t cellId = static_cast<std::uint64_t>(cy) * L.ncx + cx;
  const std::int32_t z_index = cx * L.ncy + cy;
  if (ux >= 0)
    makeStroke(L, ux, uy, cellId, z_index, out);
  else if (sum > L.style->threshold * area)
    makeStroke(L, bx, by, cellId, z_index, out);
}

/// The author's grid point (ix*g, iy*g): the error summed over the window of
/// half-width floor(g/2) around it, compared with T*g^2, the stroke started at
/// the window's first largest-error pixel in column-major order (the grid
/// point when no error is positive). With the paper's start rule a window
/// with bare pixels gets a stroke from the bare pixel nearest the grid point.
void strokeOfAuthorCell(const LayerContext& L, int ix, int iy, ChunkStrokes& out) {
  const int g = L.g, half = g / 2;
  const int gx = ix * g, gy = iy * g;
  const int xa = std::max(0, gx - half), xb = std::min(L.width - 1, gx + half);
  const int ya = std::max(0, gy - half), yb = std::min(L.height - 1, gy + half);
  const bool authorStart = L.rules.start;
  double total = 0, maxErr = 0;
  int cx = gx, cy = gy;
  long long bestBare = std::numeric_limits<long long>::max();
  int ux = -1, uy = -1;
  if (authorStart && L.trace.error) {
    // The same sums from the error image, inline: a bare pixel's -1 is his
    // 2^31 - 1, and the largest error is found on the integers (the square
    // root is strictly increasing on them, so the same pixel wins).
    std::int32_t maxSq = 0;
    for (int x = xa; x <= xb; ++x) {
      const std::int32_t* col = L.trace.error + x;
      for (int y = ya; y <= yb; ++y) {
        const std::int32_t v = col[static_cast<size_t>(y) * L.width];
        const std::int32_t sq = v < 0 ? std::numeric_limits<std::int32_t>::max() : v;
        total += std::sqrt(static_cast<double>(sq));
        if (sq > maxSq) cx = x, cy = y, maxSq = sq;
      }
    }
  } else {
    for (int x = xa; x <= xb; ++x)
      for (int y = ya; y <= yb; ++y) {
        const size_t i = static_cast<size_t>(y) * L.width + x;
        if (!authorStart && !(L.flags[i] & detail::kTouched)) {
          const long long d2 =
              static_cast<long long>(x - gx) * (x - gx) + static_cast<long long>(y - gy) * (y - gy);
          if (d2 < bestBare) bestBare = d2, ux = x, uy = y;
          continue;
        }
        const double e = detail::authorError(L.trace, i);
        total += e;
        if (e > maxErr) cx = x, cy = y, maxErr = e;
      }
  }
  const std::uint64_t cellId = static_cast<std::uint64_t>(iy) * L.ncx + ix;
  const std::int32_t z_index = ix * L.ncy + iy;
  if (ux >= 0)
    makeStroke(L, ux, uy, cellId, z_index, out);
  else if (total > L.style->threshold * g * g)
    makeStroke(L, cx, cy, cellId, z_index, out);
}

/// `keys` sorted by their high 32 bits, stably (three passes of 11 bits; the
/// low words ride along): when the low words come in increasing order this is
/// the order std::sort gives the whole keys, at a few instructions per key.
/// Returns the sorted keys, which are in `scratch` (reused storage); `keys` is
/// overwritten.
const std::uint64_t* sortByHighWord(LargeArray<std::uint64_t>& keys,
                                    LargeArray<std::uint64_t>& scratch) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  const size_t n = keys.size();
  scratch.resize(n);
  std::uint64_t* from = keys.data();
  std::uint64_t* to = scratch.data();
  std::vector<size_t> start(kBuckets);
  for (const int shift : {32, 32 + kBits, 32 + 2 * kBits}) {
    std::fill(start.begin(), start.end(), 0);
    for (size_t i = 0; i < n; ++i) ++start[(from[i] >> shift) & (kBuckets - 1)];
    for (size_t b = 0, total = 0; b < kBuckets; ++b) {
      const size_t c = start[b];
      start[b] = total;
      total += c;
    }
    for (size_t i = 0; i < n; ++i) to[start[(from[i] >> shift) & (kBuckets - 1)]++] = from[i];
    std::swap(from, to);
  }
  return from;  // scratch: three passes
}

/// Rows of the bands the figures are summed over.
constexpr int kBandRows = 32;

/// A stroke of the layer ready to composite (one cache line): a copy of the
/// stroke and pointers into the storage of the chunk that made it.
struct alignas(64) StrokeRef {
  RasterStroke stroke;
  const Segment* segments;  // the chunk's segments (stroke.seg_begin indexes them)
  const Vec2f* points;      // its control points
  int point_count;
};
/// Blocks the compositing is split into: small enough for a core's cache.
constexpr int kBlockRows = 32, kBlockCols = 256;
/// How many strokes ahead the compositing loop prefetches.
constexpr int kPrefetch = 4;
/// Slices of the painting order binned in parallel.
constexpr int kBinSlices = 16;
/// Chunks of cell rows (columns, in the author's cell order) a layer's stroke
/// making is split into.
constexpr int kChunks = 16;
/// Rows of the bands the sequence compositor paints in parallel.
constexpr int kSequenceBandRows = 16;

/// paint(); `storage`, when given, holds the photo's own pixels (RGB, the
/// same size as the output) and becomes the output's storage, the photo
/// converted in place.
Painting paintInto(const Image& photo, std::vector<float>* storage, const StrokeGuide& guide,
                   const PaintOptions& options) {
  using Clock = std::chrono::steady_clock;
  if (photo.empty() || photo.width <= 0 || photo.height <= 0)
    throw InvalidInputError("paint: the photo is empty (" + std::to_string(photo.width) + "x" +
                            std::to_string(photo.height) + ")");
  if (photo.channels < 1 || photo.channels > 4 ||
      photo.pixels.size() != static_cast<size_t>(photo.width) * photo.height * photo.channels)
    throw InvalidInputError("paint: the photo has " + std::to_string(photo.channels) +
                            " channels and " + std::to_string(photo.pixels.size()) +
                            " samples, which do not match its size");
  const PaintStyle& style = options.style;
  validate(style, "paint style");
  validate(options.texture, "paint texture");
  const bool textured = options.texture.enabled();
  const int W = photo.width, H = photo.height;
  const size_t N = static_cast<size_t>(W) * H;
  if (guide.direction != Direction::Gradient &&
      (guide.field.width != W || guide.field.height != H || guide.field.data.size() != N ||
       guide.field.valid.size() != N))
    throw InvalidInputError("paint: the stroke field is " + std::to_string(guide.field.width) +
                            "x" + std::to_string(guide.field.height) + " but the photo is " +
                            std::to_string(W) + "x" + std::to_string(H));
  if (guide.direction == Direction::Blend && guide.weight.size() != N)
    throw InvalidInputError("paint: the blend weight has " + std::to_string(guide.weight.size()) +
                            " values for a " + std::to_string(W) + "x" + std::to_string(H) +
                            " photo");
  WorkerPool pool(options.threads);
  const ReferenceRules& rules = options.rules;
  // The author reads 8-bit pictures: his rules that work on 8-bit values see the photo so.
  const bool eightBitPhoto = rules.blur || rules.color;
  const std::array<float, 3> canvasColor =
      rules.canvas ? std::array<float, 3>{255.0f / 255, 243.0f / 255, 221.0f / 255}
                   : options.canvas;
  // The paper's compositing (front to back) unless a rule needs the author's.
  const bool sequenceCompositing = rules.brush || rules.order || rules.color;

  // The output image, its first 3N samples holding the photo as RGB on the
  // 0-255 scale while painting (the output has 3 or 4 channels).
  const int C = photo.channels;
  const bool hasAlpha = C == 2 || C == 4;
  const int outC = hasAlpha ? 4 : 3;
  Painting result;
  result.image.width = W;
  result.image.height = H;
  result.image.channels = outC;
  result.image.encoding = photo.encoding;
  const float* const photoData = photo.pixels.data();  // stays valid when moved below
  if (storage)
    result.image.pixels = std::move(*storage);
  else
    result.image.pixels =
        largeZeroVector<float>(N * outC, [&pool](int n, auto&& body) { pool.run(n, body); });
  float* const srcData = result.image.pixels.data();
  LargeArray<std::uint8_t> flags(N);
  // The photo as the painting reads it, rows found outside 0..255 (none for
  // an 8- or 16-bit file), set below.
  std::vector<std::uint8_t> rowOutOfRange(H, 0);
  // The z-buffer of the back-to-front sequence compositor (rule mixes).
  LargeArray<std::int32_t> zbuffer(rules.order && !(rules.brush && rules.color) ? N : 0);
  LargeArray<std::uint8_t> blurScratch(rules.blur ? 3 * N : 0);
  // The author's error image of the layer (his window and tracing rules), as
  // exact integers where reference and canvas are 8-bit (his blur and colour).
  const bool errorImage = (rules.window || rules.tracing) && rules.blur && rules.color;
  LargeArray<std::int32_t> authorErrorImage(errorImage ? N : 0);
  // The paint's height field (texture only): 0 is the bare canvas.
  LargeArray<float> relief(textured ? N : 0);
  pool.run(H, [&](int y) {
    const size_t row = static_cast<size_t>(y) * W;
    bool outOfRange = false;
    if (C == 3) {  // sample by sample (in place or not), no flags read
      outOfRange = photoRow(photoData + 3 * row, srcData + 3 * row, 3 * W, eightBitPhoto);
      std::fill(flags.data() + row, flags.data() + row + W, 0);
      if (textured) std::fill(relief.data() + row, relief.data() + row + W, 0.0f);
      rowOutOfRange[y] = outOfRange;
      return;
    }
    for (int x = 0; x < W; ++x) {
      const float* s = photoData + (row + x) * C;  // is d when converted in place
      float* d = srcData + 3 * (row + x);
      for (int k = 0; k < 3; ++k) {
        d[k] = 255.0f * (C >= 3 ? s[k] : s[0]);
        if (eightBitPhoto) d[k] = static_cast<float>(static_cast<int>(d[k] + 0.5f));  // >= 0
        outOfRange |= !(d[k] >= 0.0f && d[k] <= 255.0f);
      }
      flags[row + x] = 0;
      if (textured) relief[row + x] = 0.0f;
    }
    rowOutOfRange[y] = outOfRange;
  });
  // The author's blur makes 8-bit references of an 8-bit photo: kept as
  // bytes then (the same values, a quarter of the memory).
  const bool byteReference =
      rules.blur && eightBitPhoto &&
      std::none_of(rowOutOfRange.begin(), rowOutOfRange.end(), [](std::uint8_t o) { return o; });
  LargeArray<float> refData(byteReference ? 0 : 3 * N);
  LargeArray<std::uint8_t> refBytes(byteReference ? 3 * N : 0);
  // The canvas: with the author's 8-bit colour every painted value is an
  // 8-bit integer, kept as bytes (without paint texture, whose lighting works
  // on floats). A bare pixel's colour is the canvas colour itself (it is never
  // blended: a bare pixel takes a stroke's colour), read as `bare` below.
  const bool byteCanvas = rules.color && !textured;
  const float bare[3] = {255.0f * canvasColor[0], 255.0f * canvasColor[1], 255.0f * canvasColor[2]};
  LargeArray<float> canvas(byteCanvas ? 0 : 3 * N);
  LargeArray<std::uint8_t> canvasBytes(byteCanvas ? 3 * N : 0);
  pool.run(H, [&](int y) {
    const size_t row = static_cast<size_t>(y) * W;
    if (byteCanvas) {
      std::fill(canvasBytes.data() + 3 * row, canvasBytes.data() + 3 * (row + W), 0);
      return;
    }
    for (int x = 0; x < W; ++x)
      for (int k = 0; k < 3; ++k) canvas[3 * (row + x) + k] = bare[k];
  });
  detail::RgbPixels canvasPixels;
  if (byteCanvas)
    canvasPixels.bytes = canvasBytes.data();
  else
    canvasPixels.floats = canvas.data();
  // Pixel i of the canvas.
  const auto canvasAt = [&](size_t i, float out[3]) {
    if (byteCanvas && !(flags[i] & detail::kTouched)) {
      for (int k = 0; k < 3; ++k) out[k] = bare[k];
      return;
    }
    canvasPixels.load(i, out);
  };
  CanvasView view{byteCanvas ? nullptr : canvas.data(), flags.data(), W, H,
                  textured ? relief.data() : nullptr};
  view.rgb8 = byteCanvas ? canvasBytes.data() : nullptr;
  // Stroke storage, per chunk of cells, reused from layer to layer.
  std::vector<ChunkStrokes> chunks(kChunks);
  // The author brush's stamp tables of the layer's strokes (all chunks).
  detail::SlabArena<detail::StampRow16> stampRowTables;
  detail::SlabArena<detail::StampRow> wideStampRowTables;  // strokes too wide for 16 bits
  detail::SlabArena<std::int32_t> stampRunStarts;
  detail::SlabArena<detail::StampRun> stampRuns;
  LuminanceGradient luminanceGradient;    // Gradient and Blend, the paper's rule
  LargeArray<float> refBytesAsFloats;     // its input in a rule mix (below)
  detail::AuthorGradient authorGradient;  // Gradient and Blend, the author's rule
  // Per block, the strokes touching it in painting order:
  // binned[binStart[b], binStart[b + 1]); binOffset is scratch of the binning.
  LargeArray<int> binned;
  std::vector<int> binStart, binOffset;
  LargeArray<detail::PixelBox> paintBoxes;      // the strokes' boxes in painting order
  LargeArray<StrokeRef> strokes;                // the layer's strokes in cell order
  LargeArray<detail::SequenceStroke> sequence;  // the same for the sequence compositor
  LargeArray<std::int32_t> cellZ;               // order rule: z per column-major cell
  LargeArray<int> order, zOrder;  // painting order; the z-buffer's front-to-back order
  LargeArray<std::uint64_t> zKeys, zSortScratch;  // scratch of the z sort
  LargeArray<detail::StrokeHeight> heights;       // paint texture: per stroke in cell order

  // The designed field's largest squared norm (the same for every layer).
  float fieldMax2 = 0;
  if (guide.direction != Direction::Gradient) {
    std::vector<float> rowMax(H, 0.0f);
    pool.run(H, [&](int y) {
      rowMax[y] = DirectionSampler::fieldMaxSquaredNorm(guide.field, y, y + 1);
    });
    for (const float m : rowMax) fieldMax2 = std::max(fieldMax2, m);
  }

  const int nLayers = static_cast<int>(style.brushes.size());
  for (int layer = 0; layer < nLayers; ++layer) {
    const auto t0 = Clock::now();
    const float R = static_cast<float>(style.brushes[layer]);
    const std::string stage = "layer " + std::to_string(layer + 1) + "/" + std::to_string(nLayers) +
                              " (radius " + std::to_string(static_cast<int>(std::lround(R))) + ")";
    throwIfCancelled(options.cancel, "paint");
    report(options.progress, 0.0, stage);

    const float* refFloats = nullptr;  // the float reference (unless byteReference)
    const auto rowsInParallel = [&pool](int n, auto&& body) { pool.run(n, body); };
    if (byteReference) {
      detail::authorBlur(srcData, refBytes.data(), blurScratch.data(), W, H, style.blur * R,
                         rowsInParallel);
    } else if (rules.blur) {
      detail::authorBlur(srcData, refData.data(), blurScratch.data(), W, H, style.blur * R,
                         rowsInParallel);
      refFloats = refData.data();
    } else {
      const double sigma = style.blur * R;
      if (sigma > 0) {
        const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;  // +-3 sigma
        paper_filters::api().gaussian_blur(srcData, refData.data(), W, H, k, sigma, pool.size());
        refFloats = refData.data();
      } else {
        refFloats = srcData;
      }
    }
    detail::RgbPixels refPixels;
    if (byteReference)
      refPixels.bytes = refBytes.data();
    else
      refPixels.floats = refFloats;
    const bool needGradient = guide.direction != Direction::Field;
    const FieldGrid* gradient = nullptr;
    if (needGradient && !rules.gradient) {
      const float* floats = refFloats;
      if (byteReference) {  // a rule mix: the paper's gradient of the author's blur
        refBytesAsFloats.resize(3 * N);
        pool.run(H, [&](int y) {
          const size_t row = 3 * static_cast<size_t>(y) * W;
          for (size_t i = row; i < row + 3 * static_cast<size_t>(W); ++i)
            refBytesAsFloats[i] = static_cast<float>(refBytes[i]);
        });
        floats = refBytesAsFloats.data();
      }
      gradient = &luminanceGradient(floats, W, H, pool);
    }
    if (needGradient && rules.gradient) {
      authorGradient.resize(W, H);
      pool.run(H, [&](int y) { authorGradient.fill(refPixels, y, y + 1); });
    }
    const DirectionSampler dir(
        guide, gradient, needGradient && rules.gradient ? &authorGradient : nullptr, R, fieldMax2);

    LayerContext L;
    L.width = W;
    L.height = H;
    L.radius = R;
    L.g = rules.window ? std::max(1, static_cast<int>(style.grid * R))
                       : std::max(1, static_cast<int>(std::lround(style.grid * R)));
    L.ncx = (W + L.g - 1) / L.g;
    L.ncy = (H + L.g - 1) / L.g;
    L.style = &style;
    L.ref = refPixels;
    L.canvas = canvasPixels;
    L.flags = flags.data();
    L.dir = &dir;
    L.seed = options.seed;
    L.layer = layer;
    L.rules = rules;
    L.trace.width = W;
    L.trace.height = H;
    L.trace.radius = R;
    L.trace.style = &style;
    L.trace.ref = refPixels;
    L.trace.canvas = canvasPixels;
    L.trace.flags = flags.data();
    L.trace.dir = &dir;
    L.trace.author_filter = rules.filter;
    if (errorImage) {
      pool.run(H, [&](int y) {
        detail::authorErrors(L.trace, static_cast<size_t>(y) * W, static_cast<size_t>(y + 1) * W,
                             authorErrorImage.data());
      });
      L.trace.error = authorErrorImage.data();
    }
    const int ncx = L.ncx, ncy = L.ncy;

    // Strokes against the canvas before this layer (parallel, deterministic:
    // chunk c makes the strokes of cell rows [c*ncy/kChunks, (c+1)*ncy/kChunks),
    // or of cell columns in the author's column-major cell order). The
    // author's filter memory runs from stroke to stroke, so with it the cells
    // are one chunk.
    const bool columnMajor = rules.order;
    const int units = columnMajor ? ncx : ncy;
    const int nChunks = rules.filter && style.curvature < 1 ? 1 : kChunks;
    stampRowTables.clear();
    wideStampRowTables.clear();
    stampRunStarts.clear();
    stampRuns.clear();
    pool.run(nChunks, [&](int c) {
      ChunkStrokes& r = chunks[c];
      r.clear();
      detail::SlabArena<detail::StampRow16>::Writer rowWriter(stampRowTables);
      detail::SlabArena<detail::StampRow>::Writer wideRowWriter(wideStampRowTables);
      detail::SlabArena<std::int32_t>::Writer firstWriter(stampRunStarts);
      detail::SlabArena<detail::StampRun>::Writer runWriter(stampRuns);
      r.stamp_writers = {&rowWriter, &wideRowWriter, &firstWriter, &runWriter};
      const int u0 = static_cast<int>(static_cast<long long>(c) * units / nChunks);
      const int u1 = static_cast<int>(static_cast<long long>(c + 1) * units / nChunks);
      for (int u = u0; u < u1 && !cancelRequested(options.cancel); ++u) {
        const int across = columnMajor ? ncy : ncx;
        for (int v = 0; v < across; ++v) {
          const int cx = columnMajor ? u : v, cy = columnMajor ? v : u;
          if (rules.window)
            strokeOfAuthorCell(L, cx, cy, r);
          else
            strokeOfPaperCell(L, cx, cy, r);
        }
      }
      if (!rules.brush) {
        for (RasterStroke& s : r.strokes) {
          const detail::PixelBox b = detail::strokeBox(s, r.segments.data(), W, H);
          s.row_begin = b.row_begin;
          s.row_end = b.row_end;
          s.col_begin = b.col_begin;
          s.col_end = b.col_end;
        }
      } else {
        const int Ri = std::max(1, static_cast<int>(std::lround(R)));
        for (size_t i = 0; i < r.strokes.size(); ++i) {
          const detail::StampRows& sr = r.stamp_views[i].rows;
          RasterStroke& s = r.strokes[i];
          s.row_begin = std::max(0, sr.y_min - Ri);
          s.row_end = std::max(s.row_begin, std::min(H, sr.y_max + Ri));
          s.col_begin = std::max(0, sr.x_min - Ri);
          s.col_end = std::max(s.col_begin, std::min(W, sr.x_max + Ri));
        }
      }
      r.stamp_writers = {};  // the writers end here; their spans stay
    });
    throwIfCancelled(options.cancel, "paint");
    for (int c = nChunks; c < kChunks; ++c) chunks[c].clear();
    // The layer's strokes in cell order: one cache line each, a copy of the
    // stroke and pointers into its chunk's storage.
    std::vector<int> chunkStart(kChunks + 1, 0);
    size_t pointTotal = 0;
    for (int c = 0; c < kChunks; ++c) {
      chunkStart[c + 1] = chunkStart[c] + static_cast<int>(chunks[c].strokes.size());
      pointTotal += chunks[c].points.size();
    }
    // The sequence and z-buffer compositors read their own copies (below):
    // these are kept only for the texture and the recorded strokes there.
    const bool strokeRefs = !sequenceCompositing || textured || options.record_strokes;
    strokes.resize(strokeRefs ? chunkStart[kChunks] : 0);
    if (strokeRefs)
      pool.run(kChunks, [&](int c) {
        const ChunkStrokes& r = chunks[c];
        for (size_t i = 0; i < r.strokes.size(); ++i) {
          const int pb = r.point_begin[i];
          const int pe =
              i + 1 < r.strokes.size() ? r.point_begin[i + 1] : static_cast<int>(r.points.size());
          strokes[chunkStart[c] + i] = {r.strokes[i], r.segments.data(), r.points.data() + pb,
                                        pe - pb};
        }
      });
    const int nStrokes = chunkStart[kChunks];
    if (textured) {
      // The height each stroke deposits: its texture along its control points
      // (the author's mask is centred half a pixel right of and below them).
      heights.resize(nStrokes);
      pool.run(kChunks, [&](int c) {
        for (int i = chunkStart[c]; i < chunkStart[c + 1]; ++i) {
          const StrokeRef& sr = strokes[i];
          detail::StrokeHeight& h = heights[i];
          h.points = sr.points;
          h.count = sr.point_count;
          h.radius = R;
          h.shift = rules.brush ? 0.5f : 0.0f;
          detail::strokeTexturePhases(options.seed, layer, static_cast<int>(sr.points[0].x()),
                                      static_cast<int>(sr.points[0].y()), h.phase, h.wobble);
        }
      });
    }
    report(options.progress, 0.2, stage);

    // Painting order: random, or (the author's z-buffer) cell order.
    order.resize(nStrokes);
    std::iota(order.begin(), order.end(), 0);
    if (!rules.order) {
      Rng orderRng(options.seed, 0x6F72646572ull, static_cast<std::uint64_t>(layer));
      for (int i = nStrokes - 1; i > 0; --i)
        std::swap(order[i],
                  order[static_cast<int>(orderRng.below(static_cast<std::uint64_t>(i) + 1))]);
    }

    if (sequenceCompositing) {
      // The author's z values: one java.util.Random int per cell, column by column.
      if (rules.order) {
        detail::JavaRandom z(static_cast<std::int64_t>(std::floor(R)) +
                             static_cast<std::int64_t>((options.seed - 1) << 32));
        cellZ.resize(static_cast<size_t>(ncx) * ncy);
        for (auto& v : cellZ) v = z.nextInt();
      }
      sequence.resize(nStrokes);
      pool.run(kChunks, [&](int c) {
        const ChunkStrokes& r = chunks[c];
        for (size_t i = 0; i < r.strokes.size(); ++i) {
          detail::SequenceStroke& q = sequence[chunkStart[c] + i];
          const RasterStroke& s = r.strokes[i];
          q.z = rules.order ? cellZ[r.z_index[i]] : 0;
          q.color = s.color;
          q.box = {s.row_begin, s.row_end, s.col_begin, s.col_end};
          q.height = textured ? &heights[chunkStart[c] + i] : nullptr;
          if (rules.brush) {
            q.stamps = r.stamp_views[i];
          } else {
            q.segments = r.segments.data();
            q.seg_begin = s.seg_begin;
            q.seg_end = s.seg_end;
          }
        }
      });
    }
    // The author's z-buffer with his brush and colour is composited front to
    // back in z order: the blocks take the strokes from the back of binOrder.
    const bool zbufferCompositing = rules.brush && rules.order && rules.color;
    if (zbufferCompositing) {
      // By z descending, ties by cell order, as one integer key per stroke.
      zKeys.resize(nStrokes);
      pool.run(kChunks, [&](int c) {
        for (int i = chunkStart[c]; i < chunkStart[c + 1]; ++i) {
          const std::uint32_t zDesc =
              0x7FFFFFFFu - static_cast<std::uint32_t>(sequence[i].z);  // wraps
          zKeys[i] = (static_cast<std::uint64_t>(zDesc) << 32) | static_cast<std::uint32_t>(i);
        }
      });
      const std::uint64_t* sorted = sortByHighWord(zKeys, zSortScratch);
      zOrder.resize(nStrokes);
      for (int k = 0; k < nStrokes; ++k) zOrder[k] = static_cast<int>(sorted[k] & 0xFFFFFFFFu);
    }

    const float opacity = static_cast<float>(style.opacity);
    if (!sequenceCompositing || zbufferCompositing) {
      const LargeArray<int>& binOrder = zbufferCompositing ? zOrder : order;
      const detail::StampMask zMask(std::max(1, static_cast<int>(std::lround(R))), style.opacity);
      // Blocks of the canvas.
      const int nBlockRows = (H + kBlockRows - 1) / kBlockRows;
      const int nBlockCols = (W + kBlockCols - 1) / kBlockCols;
      const int nBlocks = nBlockRows * nBlockCols;
      // Slice c of the painting order, [first, second).
      const auto slice = [&](int c) {
        return std::pair<int, int>(
            static_cast<int>(static_cast<long long>(c) * nStrokes / kBinSlices),
            static_cast<int>(static_cast<long long>(c + 1) * nStrokes / kBinSlices));
      };
      // The boxes in painting order.
      paintBoxes.resize(nStrokes);
      pool.run(kBinSlices, [&](int c) {
        const auto [k0, k1] = slice(c);
        for (int k = k0; k < k1; ++k) {
          if (zbufferCompositing) {
            paintBoxes[k] = sequence[binOrder[k]].box;
            continue;
          }
          const RasterStroke& s = strokes[binOrder[k]].stroke;
          paintBoxes[k] = {s.row_begin, s.row_end, s.col_begin, s.col_end};
        }
      });
      // Binning by slices of the painting order, in parallel: count per slice
      // and block, turn the counts into offsets, then fill.
      const auto forBlocksOf = [&](int k, auto&& f) {
        const detail::PixelBox& s = paintBoxes[k];
        if (s.row_end <= s.row_begin || s.col_end <= s.col_begin) return;
        for (int by = s.row_begin / kBlockRows; by <= (s.row_end - 1) / kBlockRows; ++by)
          for (int bx = s.col_begin / kBlockCols; bx <= (s.col_end - 1) / kBlockCols; ++bx)
            f(by * nBlockCols + bx);
      };
      binOffset.assign(static_cast<size_t>(kBinSlices) * nBlocks, 0);
      pool.run(kBinSlices, [&](int c) {
        int* count = binOffset.data() + static_cast<size_t>(c) * nBlocks;
        const auto [k0, k1] = slice(c);
        for (int k = k0; k < k1; ++k) forBlocksOf(k, [&](int b) { ++count[b]; });
      });
      binStart.assign(nBlocks + 1, 0);
      for (int b = 0, total = 0; b < nBlocks; ++b) {
        binStart[b] = total;
        for (int c = 0; c < kBinSlices; ++c) {
          int& o = binOffset[static_cast<size_t>(c) * nBlocks + b];
          const int n = o;
          o = total;
          total += n;
        }
        binStart[b + 1] = total;
      }
      binned.resize(binStart[nBlocks]);
      pool.run(kBinSlices, [&](int c) {
        int* at = binOffset.data() + static_cast<size_t>(c) * nBlocks;
        const auto [k0, k1] = slice(c);
        for (int k = k0; k < k1; ++k) forBlocksOf(k, [&](int b) { binned[at[b]++] = binOrder[k]; });
      });
      std::mutex progressMutex;
      int blocksDone = 0;
      pool.run(nBlocks, [&](int b) {
        if (cancelRequested(options.cancel)) return;
        detail::PixelBox box;
        box.row_begin = (b / nBlockCols) * kBlockRows;
        box.row_end = std::min(H, box.row_begin + kBlockRows);
        box.col_begin = (b % nBlockCols) * kBlockCols;
        box.col_end = std::min(W, box.col_begin + kBlockCols);
        const int* bin = binned.data() + binStart[b];
        const int nb = binStart[b + 1] - binStart[b];
        if (zbufferCompositing) {
          detail::ZBufferCompositor block(view, box, zMask);
          for (int k = nb - 1; k >= 0 && !block.done(); --k) {
            // As below: the stroke 2*kPrefetch ahead, the row table of the one
            // kPrefetch ahead (strokes come in z order, scattered in memory).
            if (k >= 2 * kPrefetch) {
              const char* ahead = reinterpret_cast<const char*>(&sequence[bin[k - 2 * kPrefetch]]);
              __builtin_prefetch(ahead);
              __builtin_prefetch(ahead + sizeof(detail::SequenceStroke) - 1);
            }
            if (k >= kPrefetch) __builtin_prefetch(sequence[bin[k - kPrefetch]].stamps.table());
            block.add(sequence[bin[k]], bin[k]);
          }
          block.finish();
          const std::lock_guard<std::mutex> lock(progressMutex);
          ++blocksDone;
          report(options.progress, 0.2 + 0.8 * blocksDone / nBlocks, stage);
          return;
        }
        detail::BlockCompositor block(view, box, opacity);
        for (int k = nb - 1; k >= 0 && !block.done(); --k) {
          // Prefetch the stroke 2*kPrefetch ahead, and the segments of the one
          // kPrefetch ahead (whose stroke was prefetched kPrefetch steps ago).
          if (k >= 2 * kPrefetch) __builtin_prefetch(&strokes[bin[k - 2 * kPrefetch]]);
          if (k >= kPrefetch) {
            const StrokeRef& ahead = strokes[bin[k - kPrefetch]];
            __builtin_prefetch(ahead.segments + ahead.stroke.seg_begin);
          }
          const StrokeRef& sr = strokes[bin[k]];
          block.addBelow(sr.stroke, sr.segments, textured ? &heights[bin[k]] : nullptr);
        }
        block.finish();
        const std::lock_guard<std::mutex> lock(progressMutex);
        ++blocksDone;
        report(options.progress, 0.2 + 0.8 * blocksDone / nBlocks, stage);
      });
    } else {
      if (rules.order)
        pool.run(H, [&](int y) {
          std::fill(zbuffer.data() + static_cast<size_t>(y) * W,
                    zbuffer.data() + static_cast<size_t>(y + 1) * W,
                    std::numeric_limits<std::int32_t>::max());
        });
      // Bands of rows, each with its strokes in painting order.
      const int nBands = (H + kSequenceBandRows - 1) / kSequenceBandRows;
      binStart.assign(nBands + 1, 0);
      for (int k = 0; k < nStrokes; ++k) {
        const detail::PixelBox& b = sequence[order[k]].box;
        if (b.row_end <= b.row_begin) continue;
        for (int band = b.row_begin / kSequenceBandRows;
             band <= (b.row_end - 1) / kSequenceBandRows; ++band)
          ++binStart[band + 1];
      }
      for (int b = 0; b < nBands; ++b) binStart[b + 1] += binStart[b];
      binned.resize(binStart[nBands]);
      binOffset.assign(binStart.begin(), binStart.end() - 1);
      for (int k = 0; k < nStrokes; ++k) {
        const detail::PixelBox& b = sequence[order[k]].box;
        if (b.row_end <= b.row_begin) continue;
        for (int band = b.row_begin / kSequenceBandRows;
             band <= (b.row_end - 1) / kSequenceBandRows; ++band)
          binned[binOffset[band]++] = order[k];
      }
      const detail::StampMask mask(std::max(1, static_cast<int>(std::lround(R))), style.opacity);
      detail::SequenceOptions so;
      so.zbuffer = rules.order;
      so.eight_bit = rules.color;
      so.stamped = rules.brush;
      so.radius = R;
      so.opacity = style.opacity;
      std::mutex progressMutex;
      int bandsDone = 0;
      pool.run(nBands, [&](int b) {
        if (cancelRequested(options.cancel)) return;
        const int y0 = b * kSequenceBandRows, y1 = std::min(H, y0 + kSequenceBandRows);
        detail::compositeBand(view, zbuffer.data(), y0, y1, sequence.data(),
                              binned.data() + binStart[b], binStart[b + 1] - binStart[b], mask, so);
        const std::lock_guard<std::mutex> lock(progressMutex);
        ++bandsDone;
        report(options.progress, 0.2 + 0.8 * bandsDone / nBands, stage);
      });
    }

    throwIfCancelled(options.cancel, "paint");
    // Figures of the layer.
    const int nBands = (H + kBandRows - 1) / kBandRows;
    std::vector<double> errSum(nBands, 0.0);
    std::vector<long long> uncovered(nBands, 0);
    pool.run(nBands, [&](int b) {
      const int y0 = b * kBandRows, y1 = std::min(H, y0 + kBandRows);
      double e = 0;
      long long u = 0;
      thread_local std::vector<float> dist;
      for (int y = y0; y < y1; ++y) {
        const float* s = srcData + 3 * static_cast<size_t>(y) * W;
        const size_t row = static_cast<size_t>(y) * W;
        if (byteCanvas) {
          dist.resize(W);
          u += byteRowFigures(s, canvasBytes.data() + 3 * row, flags.data() + row, bare, W,
                              dist.data());
          for (int x = 0; x < W; ++x) e += dist[x];
          continue;
        }
        for (int x = 0; x < W; ++x) {
          float c[3];
          canvasAt(row + x, c);
          e += dist3(s + 3 * x, c);
          u += !(flags[row + x] & detail::kCovered);
        }
      }
      errSum[b] = e;
      uncovered[b] = u;
    });
    LayerStats st;
    st.radius = R;
    st.grid_step = L.g;
    st.cells = ncx * ncy;
    st.strokes = nStrokes;
    st.cell_share = st.cells > 0 ? static_cast<double>(nStrokes) / st.cells : 0.0;
    st.mean_control_points = nStrokes > 0 ? static_cast<double>(pointTotal) / nStrokes : 0.0;
    st.mean_error = std::accumulate(errSum.begin(), errSum.end(), 0.0) / static_cast<double>(N);
    st.uncovered_pixels = std::accumulate(uncovered.begin(), uncovered.end(), 0LL);
    st.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    result.layers.push_back(st);

    if (options.record_strokes) {
      for (int k = 0; k < nStrokes; ++k) {
        const int s = order[k];
        Stroke out;
        out.layer = layer;
        out.radius = R;
        out.color = strokes[s].stroke.color;
        out.points.assign(strokes[s].points, strokes[s].points + strokes[s].point_count);
        result.strokes.push_back(std::move(out));
      }
    }
    report(options.progress, 1.0, stage);
  }

  // Paint texture: the painting lit as its height field.
  if (textured) {
    const int nBands = (H + kBandRows - 1) / kBandRows;
    pool.run(nBands, [&](int b) {
      detail::shadeRows(canvas.data(), relief.data(), W, H, b * kBandRows,
                        std::min(H, (b + 1) * kBandRows), options.texture);
    });
  }

  // The canvas into the output (the photo it held is no longer needed).
  pool.run(H, [&](int y) {
    const size_t row = static_cast<size_t>(y) * W;
    if (byteCanvas && outC == 3)
      return byteRowOut(canvasBytes.data() + 3 * row, flags.data() + row, bare, W,
                        srcData + 3 * row);
    for (int x = 0; x < W; ++x) {
      const size_t i = row + x;
      float* d = srcData + i * outC;
      float c[3];
      canvasAt(i, c);
      for (int k = 0; k < 3; ++k) d[k] = std::clamp(c[k] / 255.0f, 0.0f, 1.0f);
      if (hasAlpha) d[3] = photoData[i * C + C - 1];  // (never in place)
    }
  });
  return result;
}

}  // namespace

Painting paint(const Image& photo, const StrokeGuide& guide, const PaintOptions& options) {
  return paintInto(photo, nullptr, guide, options);
}

Painting paint(Image&& photo, const StrokeGuide& guide, const PaintOptions& options) {
  const bool inPlace = photo.channels == 3 && photo.width > 0 && photo.height > 0 &&
                       photo.pixels.size() == static_cast<size_t>(photo.width) * photo.height * 3;
  return paintInto(photo, inPlace ? &photo.pixels : nullptr, guide, options);
}

}  // namespace vfd::painterly
