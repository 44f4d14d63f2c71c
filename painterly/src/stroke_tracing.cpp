#include "stroke_tracing.hpp"
#include "cpu_clones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfd::painterly::detail {

using Vec2f = Eigen::Vector2f;
using Vec2d = Eigen::Vector2d;

const double kAuthorBareError = std::sqrt(2147483647.0);

namespace {

inline float dist3(const float* a, const float* b) {
  const float d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

inline double dist3d(const float* a, const float* b) {
  const double d0 = static_cast<double>(a[0]) - b[0], d1 = static_cast<double>(a[1]) - b[1],
               d2 = static_cast<double>(a[2]) - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

size_t pixelIndex(const Vec2f& p, int w, int h) {
  const int x = std::clamp(static_cast<int>(std::floor(p.x())), 0, w - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y())), 0, h - 1);
  return static_cast<size_t>(y) * w + x;
}

}  // namespace

// ---- the author's gradient -----------------------------------------------

void AuthorGradient::resize(int width, int height) {
  width_ = width;
  height_ = height;
  lum_.resize(static_cast<size_t>(width) * height);
}

namespace {

/// AuthorGradient::fill on an 8-bit reference (the same integers).
VFD_CPU_CLONES void byteLuminance(const std::uint8_t* rgb, std::int16_t* lum, size_t begin,
                                  size_t end) {
  for (size_t i = begin; i < end; ++i)
    lum[i] = static_cast<std::int16_t>(
        (30 * rgb[3 * i] + 59 * rgb[3 * i + 1] + 11 * rgb[3 * i + 2]) / 100);
}

}  // namespace

void AuthorGradient::fill(const RgbPixels& ref, int y0, int y1) {
  if (ref.bytes)
    return byteLuminance(ref.bytes, lum_.data(), static_cast<size_t>(y0) * width_,
                         static_cast<size_t>(y1) * width_);
  for (size_t i = static_cast<size_t>(y0) * width_; i < static_cast<size_t>(y1) * width_; ++i) {
    float c[3];
    ref.load(i, c);
    const int r = static_cast<int>(c[0]), g = static_cast<int>(c[1]), b = static_cast<int>(c[2]);
    lum_[i] = static_cast<std::int16_t>((30 * r + 59 * g + 11 * b) / 100);
  }
}

Vec2d AuthorGradient::at(int x, int y) const {
  if (x > 0 && y > 0 && x < width_ - 1 && y < height_ - 1) {
    const std::int16_t* a = lum_.data() + static_cast<size_t>(y - 1) * width_ + x;
    const std::int16_t* b = a + width_;
    const std::int16_t* c = b + width_;
    const int gx = (a[1] - a[-1]) + 2 * (b[1] - b[-1]) + (c[1] - c[-1]);
    const int gy = (c[-1] - a[-1]) + 2 * (c[0] - a[0]) + (c[1] - a[1]);
    return Vec2d(gx, gy);
  }
  const auto L = [&](int xx, int yy) -> int {
    if (xx < 0 || yy < 0 || xx >= width_ || yy >= height_) return 0;
    return lum_[static_cast<size_t>(yy) * width_ + xx];
  };
  const int gx = (L(x + 1, y - 1) - L(x - 1, y - 1)) + 2 * (L(x + 1, y) - L(x - 1, y)) +
                 (L(x + 1, y + 1) - L(x - 1, y + 1));
  const int gy = (L(x - 1, y + 1) - L(x - 1, y - 1)) + 2 * (L(x, y + 1) - L(x, y - 1)) +
                 (L(x + 1, y + 1) - L(x + 1, y - 1));
  return Vec2d(gx, gy);
}

// ---- directions ------------------------------------------------------------

DirectionSampler::DirectionSampler(const StrokeGuide& guide, const FieldGrid* gradient,
                                   const AuthorGradient* author, double R, float field_max2)
    : guide_(guide), gradient_(gradient), author_(author), radius_(R) {
  if (guide.direction != Direction::Gradient)
    field_eps2_ = std::max(1e-12f * field_max2, std::numeric_limits<float>::min());
}

float DirectionSampler::fieldMaxSquaredNorm(const FieldGrid& field, int y0, int y1) {
  float mx = 0;
  const Vec2f* v = field.data.data();
  for (size_t i = static_cast<size_t>(y0) * field.width; i < static_cast<size_t>(y1) * field.width;
       ++i)
    mx = std::max(mx, v[i].squaredNorm());  // std::max(mx, NaN) is mx
  return mx;
}

bool DirectionSampler::field(const Vec2f& p, Vec2f& d) const {
  const FieldGrid& f = guide_.field;
  if (!f.valid[pixelIndex(p, f.width, f.height)]) return false;
  const Vec2f v = f.bilinear(p.x(), p.y());
  const float n2 = v.squaredNorm();
  if (!(n2 > field_eps2_)) return false;
  d = v / std::sqrt(n2);
  return true;
}

bool DirectionSampler::normal(const Vec2f& p, Vec2f& d) const {
  if (author_) {
    Vec2d a;
    if (!authorNormal(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())), a))
      return false;
    d = (a / a.norm()).cast<float>();
    return true;
  }
  const Vec2f g = gradient_->bilinear(p.x(), p.y());
  const float n = g.norm();
  // Sobel/8 of the 0-255 luminance: units per pixel.
  if (!(n > 1e-4f)) return false;
  d = Vec2f(-g.y(), g.x()) / n;
  return true;
}

bool DirectionSampler::authorNormal(int x, int y, Vec2d& d) const {
  const Vec2d g = author_->at(x, y);
  if (radius_ * g.norm() < 1) return false;
  d = Vec2d(-g.y(), g.x());
  return true;
}

bool DirectionSampler::blend(const Vec2f& p, bool hf, Vec2f f, bool hg, Vec2f g, Vec2f& d) const {
  if (!hf && !hg) return false;
  if (!hf) return d = g, true;
  if (!hg) return d = f, true;
  const float w = guide_.weight[pixelIndex(p, guide_.field.width, guide_.field.height)];
  if (g.dot(f) < 0) g = -g;
  const Vec2f b = w * f + (1 - w) * g;
  const float n = b.norm();
  if (n <= 1e-6f) return d = f, true;
  d = b / n;
  return true;
}

bool DirectionSampler::operator()(const Vec2f& p, Vec2f& d) const {
  switch (guide_.direction) {
    case Direction::Field:
      return field(p, d);
    case Direction::Gradient:
      return normal(p, d);
    case Direction::Blend: {
      Vec2f f = Vec2f::Zero(), g = Vec2f::Zero();
      const bool hf = field(p, f), hg = normal(p, g);
      return blend(p, hf, f, hg, g, d);
    }
  }
  return false;
}

bool DirectionSampler::authorPoint(double cx, double cy, Vec2d& d) const {
  if (guide_.direction == Direction::Gradient && author_)
    return authorNormal(static_cast<int>(cx), static_cast<int>(cy), d);
  // Everything else at the centre of the author's pixel.
  const Vec2f p(static_cast<float>(cx + 0.5), static_cast<float>(cy + 0.5));
  Vec2f u;
  if (!(*this)(p, u)) return false;
  d = u.cast<double>();
  return true;
}

// ---- tracing -----------------------------------------------------------------

double authorError(const TraceInput& in, size_t i) {
  if (in.error) {
    const std::int32_t e = in.error[i];
    return e < 0 ? kAuthorBareError : std::sqrt(static_cast<double>(e));
  }
  if (!(in.flags[i] & kTouched)) return kAuthorBareError;
  float r[3], c[3];
  in.ref.load(i, r);
  in.canvas.load(i, c);
  return dist3d(r, c);
}

namespace {

/// authorErrors on 8-bit reference and canvas: there the differences are
/// integers already (the float path's conversions are exact).
VFD_CPU_CLONES void byteErrors(const std::uint8_t* ref, const std::uint8_t* canvas,
                               const std::uint8_t* flags, size_t begin, size_t end,
                               std::int32_t* error) {
  for (size_t i = begin; i < end; ++i) {
    const int d0 = ref[3 * i] - canvas[3 * i], d1 = ref[3 * i + 1] - canvas[3 * i + 1],
              d2 = ref[3 * i + 2] - canvas[3 * i + 2];
    error[i] = flags[i] & kTouched ? d0 * d0 + d1 * d1 + d2 * d2 : -1;
  }
}

}  // namespace

void authorErrors(const TraceInput& in, size_t begin, size_t end, std::int32_t* error) {
  if (in.ref.bytes && in.canvas.bytes)
    return byteErrors(in.ref.bytes, in.canvas.bytes, in.flags, begin, end, error);
  for (size_t i = begin; i < end; ++i) {
    if (!(in.flags[i] & kTouched)) {
      error[i] = -1;
      continue;
    }
    float r[3], c[3];
    in.ref.load(i, r);
    in.canvas.load(i, c);
    const int d0 = static_cast<int>(r[0] - c[0]), d1 = static_cast<int>(r[1] - c[1]),
              d2 = static_cast<int>(r[2] - c[2]);
    error[i] = d0 * d0 + d1 * d1 + d2 * d2;
  }
}

void tracePaper(const TraceInput& in, int x0, int y0, const std::array<float, 3>& color,
                Vec2f& memory, LargeArray<Vec2f>& points) {
  const PaintStyle& st = *in.style;
  Vec2f p(x0 + 0.5f, y0 + 0.5f);
  points.push_back(p);
  Vec2f last(0, 0);
  const float fc = static_cast<float>(st.curvature);
  for (int i = 1; i <= st.max_length; ++i) {
    const int px = static_cast<int>(p.x()), py = static_cast<int>(p.y());
    const size_t pi = static_cast<size_t>(py) * in.width + px;
    if (i > st.min_length && (in.flags[pi] & kTouched)) {
      float r[3], c[3];
      in.ref.load(pi, r);
      in.canvas.load(pi, c);
      if (dist3(r, c) < dist3(r, color.data())) break;
    }
    Vec2f d = Vec2f::Zero();
    if (!(*in.dir)(p, d)) break;
    if (in.author_filter) {
      // Unnormalised memory carried over from the previous stroke; no flip
      // against it on a stroke's first step.
      if (i > 1 && memory.dot(d) < 0) d = -d;
      d = (1 - fc) * memory + fc * d;
      memory = d;
      const float n = d.norm();
      if (!(n > 0)) break;
      d /= n;
    } else {
      if (last.dot(d) < 0) d = -d;
      d = fc * d + (1 - fc) * last;
      const float n = d.norm();
      if (!(n > 1e-6f)) break;
      d /= n;
    }
    const Vec2f q = p + in.radius * d;
    if (!(q.x() >= 0 && q.y() >= 0 && q.x() < in.width && q.y() < in.height)) break;
    points.push_back(q);
    last = d;
    p = q;
  }
}

void traceAuthor(const TraceInput& in, int x0, int y0, Vec2d& memory, std::vector<Vec2d>& points) {
  const PaintStyle& st = *in.style;
  double cx = x0, cy = y0;
  points.emplace_back(cx, cy);
  float c0[3];
  in.ref.load(static_cast<size_t>(y0) * in.width + x0, c0);
  const float color[3] = {std::floor(c0[0]), std::floor(c0[1]), std::floor(c0[2])};
  const double fc = st.curvature;
  const double length = in.radius;
  Vec2d last(0, 0);
  for (int k = 1; k <= st.max_length; ++k) {
    Vec2d d;
    if (!in.dir->authorPoint(cx, cy, d)) break;
    double ms = 1;
    if (in.author_filter) {
      if (k > 1 && memory.x() * d.x() + memory.y() * d.y() < 0) d = -d;
      d = Vec2d((1 - fc) * memory.x() + fc * d.x(), (1 - fc) * memory.y() + fc * d.y());
      ms = std::sqrt(d.x() * d.x() + d.y() * d.y());
      memory = d;
      if (!(ms > 0)) break;
    } else {
      d /= d.norm();
      if (last.dot(d) < 0) d = -d;
      d = fc * d + (1 - fc) * last;
      const double n = d.norm();
      if (!(n > 1e-6)) break;
      d /= n;
      last = d;
    }
    cx = cx + length * d.x() / ms;
    cy = cy + length * d.y() / ms;
    if (cx < 0 || cy < 0 || cx >= in.width || cy >= in.height) break;
    const size_t i = static_cast<size_t>(static_cast<int>(cy)) * in.width + static_cast<int>(cx);
    if (k >= st.min_length) {
      float r[3];
      in.ref.load(i, r);
      if (authorError(in, i) < dist3d(color, r)) break;
    }
    points.emplace_back(cx, cy);
  }
}

}  // namespace vfd::painterly::detail
