#include "vfd/render/field_picture.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/hash.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

struct DirGrid {
  int w = 0, h = 0;
  std::vector<Eigen::Vector2f> d;  // unit directions (0 where the field vanishes)
  std::vector<unsigned char> valid;

  // Bilinear direction at continuous pixel coordinates (centres at +0.5).
  bool at(float x, float y, float& ox, float& oy) const {
    const float fx = x - 0.5f, fy = y - 0.5f;
    if (!(fx >= -0.5f && fy >= -0.5f && fx <= w - 0.5f && fy <= h - 0.5f)) return false;
    const float cx = std::clamp(fx, 0.0f, static_cast<float>(w - 1));
    const float cy = std::clamp(fy, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(cx), w - 1),
              y0 = std::min(static_cast<int>(cy), h - 1);
    const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
    const float tx = cx - x0, ty = cy - y0;
    const size_t k00 = static_cast<size_t>(y0) * w + x0, k10 = static_cast<size_t>(y0) * w + x1;
    const size_t k01 = static_cast<size_t>(y1) * w + x0, k11 = static_cast<size_t>(y1) * w + x1;
    if (!valid[static_cast<size_t>(cy + 0.5f) * w + static_cast<size_t>(cx + 0.5f)]) return false;
    const float a = (1 - tx) * (1 - ty), b = tx * (1 - ty), c = (1 - tx) * ty, e = tx * ty;
    const Eigen::Vector2f v = a * d[k00] + b * d[k10] + c * d[k01] + e * d[k11];
    ox = v.x();
    oy = v.y();
    const float n = std::sqrt(ox * ox + oy * oy);
    if (!(n > 1e-6f)) return false;
    ox /= n;
    oy /= n;
    return true;
  }
};

// Picture with "over" blending of straight colours.
struct Canvas {
  Image& img;
  void blend(int x, int y, const Rgb& c, float a) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0) return;
    a = std::min(a, 1.0f);
    float* p = &img.at(x, y, 0);
    p[0] += a * (c.r - p[0]);
    p[1] += a * (c.g - p[1]);
    p[2] += a * (c.b - p[2]);
  }
  // Anti-aliased segment of the given width.
  void segment(Vec2 a, Vec2 b, double width, const Rgb& c) {
    const double r = 0.5 * width + 1.0;
    const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - r));
    const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + r));
    const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - r));
    const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + r));
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    for (int y = std::max(y0, 0); y <= std::min(y1, img.height - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, img.width - 1); ++x) {
        const Vec2 p(x + 0.5, y + 0.5);
        const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        const double dist = (p - (a + t * d)).norm();
        blend(x, y, c, static_cast<float>(0.5 * width + 0.5 - dist));
      }
  }
  void disk(const Vec2& center, double radius, const Rgb& c) {
    const int x0 = static_cast<int>(std::floor(center.x() - radius - 1));
    const int x1 = static_cast<int>(std::ceil(center.x() + radius + 1));
    const int y0 = static_cast<int>(std::floor(center.y() - radius - 1));
    const int y1 = static_cast<int>(std::ceil(center.y() + radius + 1));
    for (int y = std::max(y0, 0); y <= std::min(y1, img.height - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, img.width - 1); ++x) {
        const double dist = (Vec2(x + 0.5, y + 0.5) - center).norm();
        blend(x, y, c, static_cast<float>(radius + 0.5 - dist));
      }
  }
};

Rgb lerp(const Rgb& a, const Rgb& b, float t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

// Dark blue -> teal -> yellow for t in [0, 1].
Rgb magnitudeMap(float t) {
  const Rgb c0{0.10f, 0.15f, 0.45f}, c1{0.10f, 0.60f, 0.55f}, c2{0.98f, 0.90f, 0.20f};
  return t < 0.5f ? lerp(c0, c1, 2 * t) : lerp(c1, c2, 2 * t - 1);
}

// Blue (t = -1, clockwise) -> white -> red (t = +1, counter-clockwise).
Rgb curlMap(float t) {
  const Rgb blue{0.20f, 0.35f, 0.85f}, white{1, 1, 1}, red{0.85f, 0.20f, 0.15f};
  return t < 0 ? lerp(white, blue, -t) : lerp(white, red, t);
}

float percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0.0f;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Line integral convolution with a box kernel of half-length L pixels, in the
// streamline-reuse form of Stalling and Hege's FastLIC: from every pixel not
// yet covered, one streamline is traced 3L one-pixel Euler steps both ways;
// every point on it whose kernel window lies on the streamline (or is cut
// only where the streamline really ends) receives the window's mean noise,
// accumulated into the pixel it lies in. The image is cut into fixed bands of
// rows, each seeding and writing only its own rows, so bands run in parallel
// and the result does not depend on the thread count.
template <class Noise>
std::vector<float> fastLic(const DirGrid& dir, const Noise& noise, int L, int threads) {
  const int W = dir.w, H = dir.h;
  const size_t n = static_cast<size_t>(W) * H;
  std::vector<float> sum(n, 0.0f);
  std::vector<unsigned short> hits(n, 0);
  const int band = std::max(32, (H + 3) / 4);  // four bands: fixed, whatever the threads
  const int bands = (H + band - 1) / band;
  const int M = 3 * std::max(L, 1);
  parallelChunks(
      bands, threads,
      [&](long long b0, long long b1, int) {
        // Points of one streamline: index M is the seed, backward points
        // below it, forward points above.
        std::vector<float> px(2 * M + 1), py(2 * M + 1);
        std::vector<double> prefix(2 * M + 2);
        for (long long b = b0; b < b1; ++b) {
          const int r0 = static_cast<int>(b) * band, r1 = std::min(H, r0 + band);
          for (int j = r0; j < r1; ++j)
            for (int i = 0; i < W; ++i) {
              const size_t k = static_cast<size_t>(j) * W + i;
              if (!dir.valid[k] || hits[k] > 0) continue;
              px[M] = i + 0.5f;
              py[M] = j + 0.5f;
              int first = M, last = M;
              bool ended[2] = {false, false};
              for (int sgn = -1; sgn <= 1; sgn += 2) {
                float x = px[M], y = py[M];
                int s = 0;
                for (; s < M; ++s) {
                  float ux, uy;
                  if (!dir.at(x, y, ux, uy)) break;
                  x += sgn * ux;
                  y += sgn * uy;
                  if (x < 0 || y < 0 || x >= W || y >= H) break;
                  const int q = M + sgn * (s + 1);
                  px[q] = x;
                  py[q] = y;
                }
                if (sgn < 0) {
                  first = M - s;
                  ended[0] = s < M;
                } else {
                  last = M + s;
                  ended[1] = s < M;
                }
              }
              prefix[first] = 0.0;
              for (int q = first; q <= last; ++q) prefix[q + 1] = prefix[q] + noise(px[q], py[q]);
              for (int q = first; q <= last; ++q) {
                const int lo = q - L, hi = q + L;
                if (((lo < first && !ended[0]) || (hi > last && !ended[1])) && q != M) continue;
                const int a = std::max(lo, first), c = std::min(hi, last);
                const int xi = static_cast<int>(px[q]), yi = static_cast<int>(py[q]);
                if (yi < r0 || yi >= r1 || xi < 0 || xi >= W) continue;
                const size_t kk = static_cast<size_t>(yi) * W + xi;
                if (!dir.valid[kk] || hits[kk] == 0xffff) continue;
                sum[kk] += static_cast<float>((prefix[c + 1] - prefix[a]) / (c - a + 1));
                ++hits[kk];
              }
            }
        }
      },
      1);
  for (size_t k = 0; k < n; ++k) sum[k] = hits[k] > 0 ? sum[k] / hits[k] : 0.5f;
  return sum;
}

}  // namespace

Rgb singularityColor(SingularityType type) {
  switch (type) {
    case SingularityType::Source:
    case SingularityType::RepellingFocus:
      return {0.0f, 0.80f, 0.0f};
    case SingularityType::Sink:
    case SingularityType::AttractingFocus:
      return {0.90f, 0.0f, 0.0f};
    case SingularityType::Saddle:
      return {1.0f, 0.90f, 0.0f};
    case SingularityType::CcwCenter:
      return {0.0f, 0.90f, 0.90f};
    case SingularityType::CwCenter:
      return {0.90f, 0.0f, 0.90f};
    case SingularityType::Degenerate:
      return {0.60f, 0.60f, 0.60f};
  }
  return {0.6f, 0.6f, 0.6f};
}

Rgb separatrixColor(Separatrix::Kind kind) {
  return kind == Separatrix::Kind::Incoming ? Rgb{0.0f, 0.75f, 0.0f} : Rgb{0.90f, 0.0f, 0.0f};
}

Rgb periodicOrbitColor() {
  return {0.15f, 0.35f, 1.0f};
}

Image fieldPicture(const VectorField& field, const FieldTopology& topology,
                   const PictureOptions& options) {
  const Mesh& mesh = field.mesh();
  if (!mesh.isPlanar())
    throw InvalidInputError("fieldPicture: the field's mesh is not a planar (z = 0) domain");
  if (options.width < 0 || options.height < 0)
    throw InvalidInputError("fieldPicture: size " + std::to_string(options.width) + " x " +
                            std::to_string(options.height) + " is negative");
  const Vec3 lo = mesh.bboxMin(), hi = mesh.bboxMax();
  const double dw = hi.x() - lo.x(), dh = hi.y() - lo.y();
  int W = options.width, H = options.height;
  if (W == 0 && H == 0) {
    W = std::max(1, static_cast<int>(std::lround(dw)));
    H = std::max(1, static_cast<int>(std::lround(dh)));
  } else if (W == 0) {
    W = std::max(1, static_cast<int>(std::lround(H * dw / dh)));
  } else if (H == 0) {
    H = std::max(1, static_cast<int>(std::lround(W * dh / dw)));
  }
  SampleGridOptions so;
  so.threads = options.threads;
  FieldGrid grid = sampleFieldGrid(field, W, H, so);
  const size_t n = static_cast<size_t>(W) * H;

  // Colour-map inputs (before the directions are normalised in place).
  std::vector<float> mag, curl;
  if (options.coloring == PictureOptions::Coloring::Magnitude) {
    mag.resize(n);
    for (size_t k = 0; k < n; ++k) mag[k] = grid.data[k].norm();
  } else if (options.coloring == PictureOptions::Coloring::Curl) {
    curl.assign(n, 0.0f);
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const int il = std::max(i - 1, 0), ir = std::min(i + 1, W - 1);
        const int ju = std::max(j - 1, 0), jd = std::min(j + 1, H - 1);
        if (ir == il || jd == ju) continue;
        const float dvy_dx = (grid.at(ir, j).y() - grid.at(il, j).y()) / (ir - il);
        const float dvx_dy = (grid.at(i, jd).x() - grid.at(i, ju).x()) / (jd - ju);
        // y points down: counter-clockwise on screen is -(dvy/dx - dvx/dy).
        curl[static_cast<size_t>(j) * W + i] = -(dvy_dx - dvx_dy);
      }
  }
  DirGrid dir;
  dir.w = W;
  dir.h = H;
  dir.d = std::move(grid.data);
  dir.valid = std::move(grid.valid);
  for (auto& v : dir.d) {
    const float m = v.norm();
    if (m > 0) v /= m;
  }

  // Noise: one value per noise cell, hashed from the seed and cell index.
  const double cell = std::max(options.noise_size, 1e-3);
  const std::uint32_t seed_hash = lowbiasHash(options.seed);
  auto noiseAt = [&](float x, float y) {
    const auto cx =
        static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(x / cell)) & 0xffff);
    const auto cy =
        static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(y / cell)) & 0xffff);
    const std::uint32_t h = lowbiasHash((cx | (cy << 16)) ^ seed_hash);
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
  };

  const int steps = std::max(0, static_cast<int>(std::lround(options.lic_length)));
  const std::vector<float> lic = fastLic(dir, noiseAt, steps, options.threads);

  // Contrast stretch to a fixed standard deviation around mid grey.
  double mean = 0, var = 0;
  size_t valid = 0;
  for (size_t k = 0; k < n; ++k)
    if (dir.valid[k]) {
      mean += lic[k];
      ++valid;
    }
  mean = valid ? mean / valid : 0.5;
  for (size_t k = 0; k < n; ++k)
    if (dir.valid[k]) var += (lic[k] - mean) * (lic[k] - mean);
  const double sd = valid ? std::sqrt(var / valid) : 0.0;
  const float gain = sd > 1e-9 ? static_cast<float>(0.2 / sd) : 1.0f;

  // Colour maps.
  // Colour maps span the 99th percentile of |curl| or the magnitude.
  float scale = 1.0f;
  const std::vector<float>& mapped = curl.empty() ? mag : curl;
  if (!mapped.empty()) {
    std::vector<float> a;
    a.reserve(n);
    for (size_t k = 0; k < n; ++k)
      if (dir.valid[k]) a.push_back(std::abs(mapped[k]));
    scale = percentile(std::move(a), 0.99);
  }
  if (!(scale > 0)) scale = 1.0f;

  Image img(W, H, 3, Encoding::SRGB);
  for (size_t k = 0; k < n; ++k) {
    float* p = &img.pixels[3 * k];
    if (!dir.valid[k]) {
      p[0] = p[1] = p[2] = 0.5f;
      continue;
    }
    const float g = std::clamp(0.5f + (lic[k] - static_cast<float>(mean)) * gain, 0.0f, 1.0f);
    Rgb c{g, g, g};
    if (options.coloring == PictureOptions::Coloring::Magnitude) {
      const Rgb m = magnitudeMap(std::min(mag[k] / scale, 1.0f));
      const float shade = 0.35f + 0.65f * g;
      c = {m.r * shade, m.g * shade, m.b * shade};
    } else if (options.coloring == PictureOptions::Coloring::Curl) {
      const Rgb m = curlMap(std::clamp(curl[k] / scale, -1.0f, 1.0f));
      const float shade = 0.35f + 0.65f * g;
      c = {m.r * shade, m.g * shade, m.b * shade};
    }
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }

  // Topology on top, in pixel coordinates.
  Canvas canvas{img};
  const double sx = dw > 0 ? W / dw : 1.0, sy = dh > 0 ? H / dh : 1.0;
  auto toPixel = [&](const Vec3& p) { return Vec2((p.x() - lo.x()) * sx, (p.y() - lo.y()) * sy); };
  for (const RegionOutline& outline : options.regions)
    for (const std::vector<Vec3>& loop : outline.loops)
      for (size_t i = 0; i < loop.size(); ++i)
        canvas.segment(toPixel(loop[i]), toPixel(loop[(i + 1) % loop.size()]), options.region_width,
                       outline.color);
  if (options.draw_separatrices)
    for (const Separatrix& s : topology.separatrices) {
      const Rgb c = separatrixColor(s.kind);
      for (size_t i = 1; i < s.points.size(); ++i)
        canvas.segment(toPixel(s.points[i - 1]), toPixel(s.points[i]), options.separatrix_width, c);
    }
  if (options.draw_periodic_orbits)
    for (const PeriodicOrbit& o : topology.periodic_orbits)
      for (size_t i = 1; i < o.points.size(); ++i)
        canvas.segment(toPixel(o.points[i - 1]), toPixel(o.points[i]), options.separatrix_width,
                       periodicOrbitColor());
  if (options.draw_singularities) {
    const Rgb black{0, 0, 0}, white{1, 1, 1};
    for (const Singularity& s : topology.singularities) {
      if (s.type != SingularityType::Saddle) continue;
      const Vec2 c = toPixel(s.position);
      for (const Vec3& d3 : {s.incoming, s.outgoing}) {
        Vec2 d(d3.x() * sx, d3.y() * sy);
        if (d.norm() == 0) continue;
        d = d.normalized() * options.cross_length;
        canvas.segment(c - d, c + d, options.cross_width, black);
      }
    }
    for (const Singularity& s : topology.singularities) {
      const Vec2 c = toPixel(s.position);
      canvas.disk(c, options.dot_radius + 1.0, black);
      canvas.disk(c, options.dot_radius, singularityColor(s.type));
      if (s.type == SingularityType::RepellingFocus || s.type == SingularityType::AttractingFocus)
        canvas.disk(c, 0.4 * options.dot_radius, white);
    }
  }
  return img;
}

}  // namespace vfd
