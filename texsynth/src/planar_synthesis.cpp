#include "vfd/texsynth/planar_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "candidate_distances.hpp"
#include "exemplar_pyramid.hpp"
#include "neighbourhood_index.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd::texsynth {

namespace {

using detail::downsample;
using detail::hashOf;
using detail::Level;

struct PixelFrame {
  // s (cos, sin) of the field's direction at the pixel, s the texture scale:
  // exemplar offset d sits at output offset s R d.
  float cs = 1, sn = 0;
  // (cos, sin) / s: output offset e sits at exemplar offset R^T e / s.
  float ics = 1, isn = 0;
};

/// The field's direction and the texture scale at the output pixel centres
/// of a level (scale 2^l); `scale` as PlanarSynthesisOptions::scale.
std::vector<PixelFrame> levelFrames(const FieldGrid& field, const std::vector<float>& scale, int w,
                                    int h, int level_scale) {
  std::vector<PixelFrame> out(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float fx = (x + 0.5f) * level_scale - 0.5f, fy = (y + 0.5f) * level_scale - 0.5f;
      const Eigen::Vector2f v = field.bilinear(fx, fy);
      const int ix = std::clamp(static_cast<int>(std::lround(fx)), 0, field.width - 1);
      const int iy = std::clamp(static_cast<int>(std::lround(fy)), 0, field.height - 1);
      const size_t k = static_cast<size_t>(iy) * field.width + ix;
      const float n = v.norm();
      const float s = scale.empty() ? 1.f : scale[k];
      float cs = 1, sn = 0;
      if (n > 1e-12f && field.valid[k]) {
        cs = v.x() / n;
        sn = v.y() / n;
      }
      out[static_cast<size_t>(y) * w + x] = {s * cs, s * sn, cs / s, sn / s};
    }
  return out;
}

class LevelSolver {
 public:
  /// parent: the coarser exemplar level and the coarser output's colours
  /// (pw x ph, parent->c channels), or null at the coarsest level.
  LevelSolver(const Level& ex, int w, int h, const std::vector<PixelFrame>& frames,
              const PlanarSynthesisOptions& o, int level, const Level* parent = nullptr,
              std::vector<float> parent_colour = {}, int pw = 0, int ph = 0)
      : ex_(ex),
        w_(w),
        h_(h),
        frames_(frames),
        o_(o),
        level_(level),
        r_(o.neighborhood / 2),
        parent_(parent),
        parent_colour_(std::move(parent_colour)),
        pw_(pw),
        ph_(ph) {
    lo_x_ = r_;
    hi_x_ = ex.w - 1 - r_;
    lo_y_ = r_;
    hi_y_ = ex.h - 1 - r_;
    colour_.assign(static_cast<size_t>(w) * h * ex.c, 0.f);
    // The neighbourhood's distance terms (candidate_distances.hpp): its rows,
    // then the parent's 3 x 3 block.
    const int side = 2 * r_ + 1;
    for (int dy = -r_; dy <= r_; ++dy) {
      for (int dx = -r_; dx <= r_; ++dx)
        terms_.addSample(((dy + r_) * side + dx + r_) * ex.c, dx, dy, ex.w, ex.c);
      terms_.endRow();
    }
    terms_.coarse_radius = 1;
    terms_.coarse_first = side * side * ex.c;
    if (!o.exact && o.coherence_set > 0)
      index_ = std::make_unique<detail::NeighbourhoodIndex>(ex, o.neighborhood, o.pca_dimensions,
                                                            o.coherence_set, o.threads);
  }

  detail::Interior interior() const { return {lo_x_, hi_x_, lo_y_, hi_y_}; }

  ExemplarCoord clampCoord(int x, int y) const {
    return {std::clamp(x, lo_x_, hi_x_), std::clamp(y, lo_y_, hi_y_)};
  }

  void randomInit(std::vector<ExemplarCoord>& s) const {
    s.resize(static_cast<size_t>(w_) * h_);
    for (long long i = 0; i < static_cast<long long>(s.size()); ++i)
      s[i] = interior().pick(hashOf(o_.seed, level_, -1, i, 0));
  }

  void refreshColour(const std::vector<ExemplarCoord>& s) {
    const int c = ex_.c;
    for (size_t i = 0; i < s.size(); ++i) {
      const float* e = ex_.at(s[i].x, s[i].y);
      std::copy(e, e + c, &colour_[i * c]);
    }
  }

  /// The output neighbourhood of pixel (x, y) read in its frame (bilinear,
  /// edges clamped), K*K*c values.
  void gather(int x, int y, float* out) const {
    const PixelFrame& f = frames_[static_cast<size_t>(y) * w_ + x];
    const int c = ex_.c;
    for (int dy = -r_; dy <= r_; ++dy)
      for (int dx = -r_; dx <= r_; ++dx) {
        const float px = x + f.cs * dx - f.sn * dy, py = y + f.sn * dx + f.cs * dy;
        const float cx = std::clamp(px, 0.f, static_cast<float>(w_ - 1));
        const float cy = std::clamp(py, 0.f, static_cast<float>(h_ - 1));
        const int x0 = std::min(static_cast<int>(cx), w_ - 1),
                  y0 = std::min(static_cast<int>(cy), h_ - 1);
        const int x1 = std::min(x0 + 1, w_ - 1), y1 = std::min(y0 + 1, h_ - 1);
        const float tx = cx - x0, ty = cy - y0;
        const float* a = &colour_[(static_cast<size_t>(y0) * w_ + x0) * c];
        const float* b = &colour_[(static_cast<size_t>(y0) * w_ + x1) * c];
        const float* d = &colour_[(static_cast<size_t>(y1) * w_ + x0) * c];
        const float* e = &colour_[(static_cast<size_t>(y1) * w_ + x1) * c];
        for (int k = 0; k < c; ++k)
          *out++ = (1 - ty) * ((1 - tx) * a[k] + tx * b[k]) + ty * ((1 - tx) * d[k] + tx * e[k]);
      }
    if (!parent_) return;
    // Wei and Levoy's two-level neighbourhood: 3 x 3 samples of the coarser
    // output around this pixel's parent position, in the same frame.
    const float bx = (x + 0.5f) / 2 - 0.5f, by = (y + 0.5f) / 2 - 0.5f;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const float px = bx + f.cs * dx - f.sn * dy, py = by + f.sn * dx + f.cs * dy;
        const int ix = std::clamp(static_cast<int>(std::lround(px)), 0, pw_ - 1);
        const int iy = std::clamp(static_cast<int>(std::lround(py)), 0, ph_ - 1);
        const float* a = &parent_colour_[(static_cast<size_t>(iy) * pw_ + ix) * c];
        for (int k = 0; k < c; ++k) *out++ = a[k];
      }
  }

  /// Values gather() writes per pixel.
  int neighbourhoodSize() const {
    return ((2 * r_ + 1) * (2 * r_ + 1) + (parent_ ? 9 : 0)) * ex_.c;
  }

  /// One correction pass (four parity sub-passes) over coordinates s.
  void correct(std::vector<ExemplarCoord>& s, int pass) {
    const int k2c = neighbourhoodSize();
    for (int sub = 0; sub < 4; ++sub) {
      refreshColour(s);
      const std::vector<ExemplarCoord> old = s;
      const int ox = sub & 1, oy = sub >> 1;
      const int rows = (h_ - oy + 1) / 2;
      parallelChunks(
          rows, o_.threads,
          [&](long long r0, long long r1, int) {
            std::vector<float> n(k2c);
            std::vector<ExemplarCoord> seen, cand;
            for (long long rr = r0; rr < r1; ++rr) {
              const int y = static_cast<int>(2 * rr + oy);
              for (int x = ox; x < w_; x += 2) {
                if (cancelRequested(o_.cancel)) return;
                const long long i = static_cast<long long>(y) * w_ + x;
                gather(x, y, n.data());
                // The current coordinate, then the candidates in order; their
                // distances in batches (candidate_distances.hpp).
                detail::BestCandidate best{old[i], std::numeric_limits<float>::infinity()};
                detail::offerCandidates(ex_, parent_, terms_, n.data(), &old[i], 1, best);
                cand.clear();
                const auto tryq = [&](ExemplarCoord q) { cand.push_back(q); };
                if (o_.exact) {
                  for (int qy = lo_y_; qy <= hi_y_; ++qy) {  // row by row: adjacent pixels
                    cand.clear();
                    for (int qx = lo_x_; qx <= hi_x_; ++qx) tryq({qx, qy});
                    detail::offerCandidates(ex_, parent_, terms_, n.data(), cand.data(),
                                            cand.size(), best);
                  }
                  cand.clear();
                } else {
                  const PixelFrame& f = frames_[i];
                  seen.clear();
                  for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                      if (dx == 0 && dy == 0) continue;
                      const int nx = x + dx, ny = y + dy;
                      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
                      // The neighbour sits at exemplar offset R(-theta)(dx, dy) / s from us.
                      const float ex = f.ics * dx + f.isn * dy, ey = -f.isn * dx + f.ics * dy;
                      detail::tryNeighbourCandidates(
                          index_.get(), old[static_cast<size_t>(ny) * w_ + nx],
                          static_cast<int>(std::lround(ex)), static_cast<int>(std::lround(ey)), ex,
                          ey, !o_.scale.empty(), interior(), seen, tryq);
                    }
                  // The non-coherent fallback: the nearest exemplar neighbourhood in
                  // PCA space (kd-tree).
                  if (index_) tryq(index_->nearest(n.data()));
                  for (int k = 0; k < o_.random_candidates; ++k)
                    tryq(interior().pick(hashOf(o_.seed, level_, pass * 4 + sub, i, k + 1)));
                }
                detail::offerCandidates(ex_, parent_, terms_, n.data(), cand.data(), cand.size(),
                                        best);
                s[i] = best.q;
              }
            }
          },
          o_.exact ? 1 : 8);
      throwIfCancelled(o_.cancel, "texsynth");
    }
  }

  /// Per-row sums added in row order: the same figure for any thread count.
  double meanError(const std::vector<ExemplarCoord>& s) {
    refreshColour(s);
    const int k2c = neighbourhoodSize();
    std::vector<double> rows(h_, 0.0);
    parallelChunks(
        h_, o_.threads,
        [&](long long y0, long long y1, int) {
          std::vector<float> n(k2c);
          for (long long y = y0; y < y1; ++y) {
            double row = 0;
            for (int x = 0; x < w_; ++x) {
              gather(x, static_cast<int>(y), n.data());
              float d = 0;
              detail::candidateDistances(ex_, parent_, terms_, n.data(),
                                         &s[static_cast<size_t>(y) * w_ + x], 1,
                                         std::numeric_limits<float>::infinity(), &d);
              row += d;
            }
            rows[y] = row;
          }
        },
        8);
    double total = 0;
    for (double r : rows) total += r;
    return total / (static_cast<double>(w_) * h_ * k2c);
  }

 private:
  const Level& ex_;
  detail::NeighbourhoodTerms terms_;
  int w_, h_;
  const std::vector<PixelFrame>& frames_;
  const PlanarSynthesisOptions& o_;
  int level_, r_;
  const Level* parent_;
  std::vector<float> parent_colour_;
  int pw_, ph_;
  int lo_x_ = 0, hi_x_ = 0, lo_y_ = 0, hi_y_ = 0;
  std::vector<float> colour_;
  std::unique_ptr<detail::NeighbourhoodIndex> index_;
};

}  // namespace

PlanarSynthesis synthesizePlanar(const Image& exemplar, const FieldGrid& field,
                                 const PlanarSynthesisOptions& o) {
  checkSynthesisOptions(o, 1, exemplar.channels);
  const int K = o.neighborhood;
  if (exemplar.width < 2 * K || exemplar.height < 2 * K)
    throw InvalidInputError(
        "exemplar is " + std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height) +
        ", too small for a " + std::to_string(K) + "x" + std::to_string(K) +
        " neighbourhood (needs at least " + std::to_string(2 * K) + " pixels a side)");
  if (field.width < 1 || field.height < 1) throw InvalidInputError("output size must be positive");
  if (o.levels < 0 || o.levels > 8) throw InvalidInputError("--levels must be 0 (auto) to 8");
  if (!o.scale.empty()) {
    if (o.scale.size() != static_cast<size_t>(field.width) * field.height)
      throw InvalidInputError("texture scale has " + std::to_string(o.scale.size()) +
                              " values for " + std::to_string(field.width) + "x" +
                              std::to_string(field.height) + " pixels");
    for (float v : o.scale)
      if (!(v > 0) || !std::isfinite(v))
        throw InvalidInputError("texture scale " + std::to_string(v) + " is not positive");
  }

  // Exemplar pyramid: stop before the short side drops below 4K (auto) or 2K.
  std::vector<Level> ex(1);
  ex[0].w = exemplar.width;
  ex[0].h = exemplar.height;
  ex[0].c = exemplar.channels;
  ex[0].px = exemplar.pixels;
  const int wanted = o.levels > 0 ? o.levels : 5;
  const int minSide = 2 * K + 2;
  while (static_cast<int>(ex.size()) < wanted) {
    const Level& last = ex.back();
    if (std::min(last.w, last.h) / 2 < minSide) break;
    if (std::max(1, field.width >> ex.size()) < 2 || std::max(1, field.height >> ex.size()) < 2)
      break;
    ex.push_back(downsample(last));
  }
  if (o.levels > 0 && static_cast<int>(ex.size()) < o.levels)
    throw InvalidInputError("--levels " + std::to_string(o.levels) + ": the exemplar allows " +
                            std::to_string(ex.size()) + " with a " + std::to_string(K) + "x" +
                            std::to_string(K) + " neighbourhood");
  const int L = static_cast<int>(ex.size());

  std::vector<ExemplarCoord> s, parent;
  int pw = 0, ph = 0;
  PlanarSynthesis out;
  out.levels = L;
  for (int l = L - 1; l >= 0; --l) {
    const int scale = 1 << l;
    const int w = (field.width + scale - 1) / scale, h = (field.height + scale - 1) / scale;
    const std::vector<PixelFrame> frames = levelFrames(field, o.scale, w, h, scale);
    std::vector<float> parent_colour;
    if (l < L - 1) {
      const Level& pe = ex[l + 1];
      parent_colour.resize(parent.size() * pe.c);
      for (size_t i = 0; i < parent.size(); ++i) {
        const float* e = pe.at(parent[i].x, parent[i].y);
        std::copy(e, e + pe.c, &parent_colour[i * pe.c]);
      }
    }
    LevelSolver solver(ex[l], w, h, frames, o, l, l < L - 1 ? &ex[l + 1] : nullptr,
                       std::move(parent_colour), pw, ph);
    if (l == L - 1) {
      solver.randomInit(s);
    } else {
      // Upsampling: child = 2 * parent + its offset from the parent's centre
      // (+-0.5 output pixels) taken into the exemplar frame.
      s.assign(static_cast<size_t>(w) * h, {});
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const ExemplarCoord q =
              parent[static_cast<size_t>(std::min(y / 2, ph - 1)) * pw + std::min(x / 2, pw - 1)];
          const PixelFrame& f = frames[static_cast<size_t>(y) * w + x];
          const float ox = (x & 1) ? 0.5f : -0.5f, oy = (y & 1) ? 0.5f : -0.5f;
          const float ex2 = f.ics * ox + f.isn * oy, ey2 = -f.isn * ox + f.ics * oy;
          s[static_cast<size_t>(y) * w + x] =
              solver.clampCoord(static_cast<int>(std::floor(2 * q.x + 0.5f + ex2)),
                                static_cast<int>(std::floor(2 * q.y + 0.5f + ey2)));
        }
    }
    // The coarsest level starts from noise: more passes (they are cheap there).
    const int passes = l == L - 1 ? 4 * o.passes + 2 : o.passes;
    for (int p = 0; p < passes; ++p) {
      solver.correct(s, p);
      report(o.progress, (L - 1 - l + (p + 1.0) / passes) / L,
             "level " + std::to_string(L - 1 - l + 1) + "/" + std::to_string(L));
    }
    if (l == 0) out.mean_error = solver.meanError(s);
    parent = s;
    pw = w;
    ph = h;
  }

  out.coords = std::move(s);
  out.image = Image(field.width, field.height, exemplar.channels, exemplar.encoding);
  const int c = exemplar.channels;
  for (size_t i = 0; i < out.coords.size(); ++i) {
    const float* e = ex[0].at(out.coords[i].x, out.coords[i].y);
    std::copy(e, e + c, &out.image.pixels[i * c]);
  }
  return out;
}

Image transferMap(const Image& map, const std::vector<ExemplarCoord>& coords, int width, int height,
                  int exemplar_width, int exemplar_height) {
  if (map.width != exemplar_width || map.height != exemplar_height)
    throw InvalidInputError("map is " + std::to_string(map.width) + "x" +
                            std::to_string(map.height) + ", the exemplar " +
                            std::to_string(exemplar_width) + "x" + std::to_string(exemplar_height));
  if (coords.size() != static_cast<size_t>(width) * height)
    throw InvalidInputError("coordinate map does not match the output size");
  Image out(width, height, map.channels, map.encoding);
  for (size_t i = 0; i < coords.size(); ++i)
    for (int k = 0; k < map.channels; ++k)
      out.pixels[i * map.channels + k] = map.at(coords[i].x, coords[i].y, k);
  return out;
}

}  // namespace vfd::texsynth
