#include "vfd/texsynth/surface_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "candidate_distances.hpp"
#include "exemplar_pyramid.hpp"
#include "neighbourhood_index.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/texsynth/surface_hierarchy.hpp"
#include "vfd/texsynth/tangent_walk.hpp"

namespace vfd::texsynth {

namespace {

using detail::hashOf;
using detail::Level;

/// A neighbourhood sample on the surface: a face and two barycentric weights.
struct Sample {
  int face = 0;
  float b1 = 0, b2 = 0;
};

/// A 1-ring neighbour and where it sits in the point's exemplar frame
/// (pixels: rounded, and as it is).
struct Neighbour {
  int vertex = 0;
  int ex = 0, ey = 0;
  float fx = 0, fy = 0;
};

class SurfaceLevelSolver {
 public:
  /// coarse: the coarser exemplar level and the coarser colours upsampled to
  /// this level's vertices (n * c), or null at the coarsest level.
  SurfaceLevelSolver(const SurfaceLevel& level, const Level& ex, const Level* coarse,
                     std::vector<float> coarse_colour, const SurfaceSynthesisOptions& o,
                     int level_index, bool exhaustive)
      : lv_(level),
        m_(*level.mesh),
        ex_(ex),
        coarse_(coarse),
        coarse_colour_(std::move(coarse_colour)),
        o_(o),
        level_(level_index),
        exhaustive_(exhaustive),
        side_(o.neighborhood),
        r_(o.neighborhood / 2),
        fine_count_(o.neighborhood * o.neighborhood),
        rc_(std::max(1, (o.neighborhood / 2 + 1) / 2)),
        coarse_count_(coarse ? (2 * rc_ + 1) * (2 * rc_ + 1) : 0) {
    n_ = m_.numVertices();
    lo_x_ = r_;
    hi_x_ = ex.w - 1 - r_;
    lo_y_ = r_;
    hi_y_ = ex.h - 1 - r_;
    buildSamples();
    buildNeighbours();
    colour_.assign(static_cast<size_t>(n_) * ex_.c, 0.f);
    known_.assign(n_, 0);
    if (!exhaustive && o.coherence_set > 0)
      index_ = std::make_unique<detail::NeighbourhoodIndex>(ex, o.neighborhood, o.pca_dimensions,
                                                            o.coherence_set, o.threads);
  }

  int numVertices() const { return n_; }
  int neighbourStart(int v) const { return nb_start_[v]; }
  int neighbourEnd(int v) const { return nb_start_[v + 1]; }
  const Neighbour& neighbour(int k) const { return nb_[k]; }

  detail::Interior interior() const { return {lo_x_, hi_x_, lo_y_, hi_y_}; }

  ExemplarCoord clampCoord(int x, int y) const {
    return {std::clamp(x, lo_x_, hi_x_), std::clamp(y, lo_y_, hi_y_)};
  }

  /// Turk's sweep then Wei and Levoy's passes, starting from `coords` (the
  /// upsampled coordinates, or anything at the coarsest level). With a
  /// texture scale the coarsest level starts from noise and is refined by
  /// full-neighbourhood passes only (as the planar mode's coarsest level): the
  /// sweep copies the structure of the bands before it along the field, so
  /// where the scale changes across the field the later bands kept the first
  /// bands' stripe period (uniform scales 0.75 and 1.5 gave periods 15.2 and
  /// 21.8 pixels for the exemplar's 16, instead of 12 and 24). Finer levels
  /// take their structure from the coarser one and keep the sweep.
  void run(std::vector<ExemplarCoord>& coords, const std::function<void(double)>& tick) {
    coords.resize(n_);
    const bool from_noise = !coarse_ && !o_.scale.empty();
    if (from_noise) {
      for (int v = 0; v < n_; ++v) coords[v] = randomCoord(0, v, 0);
    } else {
      sweep(coords);
    }
    const int passes = from_noise ? 4 * o_.passes + 2 : coarse_ ? o_.passes : o_.passes + 1;
    tick(1.0 / (passes + 1));
    for (int p = 0; p < passes; ++p) {
      refine(coords, p + 1);
      tick((p + 2.0) / (passes + 1));
    }
    refresh(coords);
  }

  /// Mean squared difference per sample value of the full neighbourhoods.
  double meanError(const std::vector<ExemplarCoord>& coords) {
    refresh(coords);
    std::vector<double> part(n_, 0.0);
    parallelChunks(
        n_, o_.threads,
        [&](long long b, long long e, int) {
          Scratch s = scratch();
          float d = 0;
          for (long long v = b; v < e; ++v) {
            gather(static_cast<int>(v), s.values.data(), s.mask.data());
            knownTerms(s);
            detail::candidateDistances(ex_, coarse_, s.terms, s.values.data(), &coords[v], 1,
                                       std::numeric_limits<float>::infinity(), &d);
            part[v] = d;
          }
        },
        256);
    double total = 0;
    for (double p : part) total += p;
    return total / (static_cast<double>(n_) * neighbourhoodValues());
  }

  const std::vector<float>& colours() const { return colour_; }

 private:
  int neighbourhoodValues() const { return (fine_count_ + coarse_count_) * ex_.c; }

  /// The neighbourhood's offsets as walks (fine grid, then coarse grid at
  /// twice the spacing, row by row; the centres are walked on their own).
  WalkFan sampleFan() const {
    std::vector<WalkFan::Stop> stops;
    auto add = [&](int r, double scale) {
      for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i)
          if (i != 0 || j != 0)
            stops.push_back({std::atan2(-static_cast<double>(j), i), std::hypot(i, j), scale});
    };
    add(r_, 1);
    if (coarse_count_) add(rc_, 2);
    return WalkFan(stops);
  }

  void buildSamples() {
    samples_.resize(static_cast<size_t>(n_) * (fine_count_ + coarse_count_));
    const WalkFan fan = sampleFan();
    const EdgeDirections directions(m_, o_.threads);
    parallelChunks(
        n_, o_.threads,
        [&](long long b, long long e, int) {
          std::vector<SurfacePoint> points(fan.size());
          auto sample = [](const SurfacePoint& p) {
            return Sample{p.face, static_cast<float>(p.bary[1]), static_cast<float>(p.bary[2])};
          };
          for (long long vi = b; vi < e; ++vi) {
            const int v = static_cast<int>(vi);
            Sample* out = &samples_[static_cast<size_t>(v) * (fine_count_ + coarse_count_)];
            fan.walk(m_, v, lv_.angle[v], lv_.spacing * lv_.scale[v], points.data(), &directions);
            const Sample centre = sample(walkFromVertex(m_, v, 0, 0));
            const SurfacePoint* p = points.data();
            for (int k = 0; k < fine_count_; ++k)
              *out++ = k == fine_count_ / 2 ? centre : sample(*p++);
            for (int k = 0; k < coarse_count_; ++k)
              *out++ = k == coarse_count_ / 2 ? centre : sample(*p++);
          }
        },
        256);
  }

  void buildNeighbours() {
    nb_start_.assign(n_ + 1, 0);
    for (int v = 0; v < n_; ++v)
      nb_start_[v + 1] = nb_start_[v] + static_cast<int>(m_.outgoing(v).size());
    nb_.resize(nb_start_[n_]);
    parallelChunks(
        n_, o_.threads,
        [&](long long b, long long e, int) {
          for (long long vi = b; vi < e; ++vi) {
            const int v = static_cast<int>(vi);
            int k = nb_start_[v];
            for (int h : m_.outgoing(v)) {
              const double psi = halfedgeFanAngle(m_, h) - lv_.angle[v];
              const double len =
                  (m_.position(m_.head(h)) - m_.position(v)).norm() / (lv_.spacing * lv_.scale[v]);
              const double fx = len * std::cos(psi), fy = -len * std::sin(psi);
              nb_[k++] = {m_.head(h), static_cast<int>(std::lround(fx)),
                          static_cast<int>(std::lround(fy)), static_cast<float>(fx),
                          static_cast<float>(fy)};
            }
          }
        },
        1024);
  }

  void refresh(const std::vector<ExemplarCoord>& coords) {
    const int c = ex_.c;
    for (int v = 0; v < n_; ++v) {
      const float* e = ex_.at(coords[v].x, coords[v].y);
      std::copy(e, e + c, &colour_[static_cast<size_t>(v) * c]);
    }
  }

  /// The neighbourhood of v from the current colours; mask[s] = 0 where the
  /// sample lands on points not synthesised yet.
  void gather(int v, float* out, char* mask) const {
    const int c = ex_.c;
    const Sample* s = &samples_[static_cast<size_t>(v) * (fine_count_ + coarse_count_)];
    for (int k = 0; k < fine_count_; ++k, out += c) {
      const Eigen::Vector3i& t = m_.face(s[k].face);
      const float w[3] = {1.f - s[k].b1 - s[k].b2, s[k].b1, s[k].b2};
      float ws = 0;
      for (int q = 0; q < 3; ++q)
        if (known_[t[q]]) ws += w[q];
      mask[k] = ws >= 0.5f;
      if (!mask[k]) continue;
      for (int ch = 0; ch < c; ++ch) out[ch] = 0;
      for (int q = 0; q < 3; ++q) {
        if (!known_[t[q]]) continue;
        const float* col = &colour_[static_cast<size_t>(t[q]) * c];
        for (int ch = 0; ch < c; ++ch) out[ch] += w[q] / ws * col[ch];
      }
    }
    for (int k = fine_count_; k < fine_count_ + coarse_count_; ++k, out += c) {
      const Eigen::Vector3i& t = m_.face(s[k].face);
      const float w[3] = {1.f - s[k].b1 - s[k].b2, s[k].b1, s[k].b2};
      mask[k] = 1;
      for (int ch = 0; ch < c; ++ch) out[ch] = 0;
      for (int q = 0; q < 3; ++q) {
        const float* col = &coarse_colour_[static_cast<size_t>(t[q]) * c];
        for (int ch = 0; ch < c; ++ch) out[ch] += w[q] * col[ch];
      }
    }
  }

  ExemplarCoord randomCoord(int pass, int v, int draw) const {
    return interior().pick(hashOf(o_.seed, level_, pass, v, draw));
  }

  /// Per-worker scratch of solve().
  struct Scratch {
    std::vector<float> values;  // the gathered neighbourhood (gather)
    std::vector<char> mask;     // its known samples
    detail::NeighbourhoodTerms terms;
    std::vector<ExemplarCoord> candidates, seen;
  };

  Scratch scratch() const {
    Scratch s;
    s.values.resize(neighbourhoodValues());
    s.mask.resize(fine_count_ + coarse_count_);
    s.terms.coarse_radius = rc_;
    s.terms.coarse_first = fine_count_ * ex_.c;
    return s;
  }

  /// The known fine samples as distance terms, row by row.
  void knownTerms(Scratch& s) const {
    s.terms.clear();
    int k = 0;
    for (int j = -r_; j <= r_; ++j) {
      for (int i = 0; i < side_; ++i, ++k)
        if (s.mask[k]) s.terms.addSample(k * ex_.c, i - r_, j, ex_.w, ex_.c);
      s.terms.endRow();
    }
  }

  /// The best coordinate for v given the state in old/colour_/known_: of the
  /// point's current coordinate and the candidates, in that order, the least
  /// distance (ties to the lower row, then column). The distances are taken
  /// in batches (candidate_distances.hpp).
  ExemplarCoord solve(int v, const std::vector<ExemplarCoord>& old, int pass, Scratch& s) const {
    gather(v, s.values.data(), s.mask.data());
    bool any = coarse_count_ > 0;
    for (int k = 0; k < fine_count_ && !any; ++k) any = s.mask[k] != 0;
    if (!any) return randomCoord(pass, v, 0);
    knownTerms(s);
    const float* n = s.values.data();
    const ExemplarCoord current = clampCoord(old[v].x, old[v].y);
    detail::BestCandidate best{current, std::numeric_limits<float>::infinity()};
    detail::offerCandidates(ex_, coarse_, s.terms, n, &current, 1, best);
    std::vector<ExemplarCoord>& cand = s.candidates;
    cand.clear();
    if (exhaustive_) {
      for (int qy = lo_y_; qy <= hi_y_; ++qy) {  // row by row: adjacent pixels
        cand.clear();
        for (int qx = lo_x_; qx <= hi_x_; ++qx) cand.push_back({qx, qy});
        detail::offerCandidates(ex_, coarse_, s.terms, n, cand.data(), cand.size(), best);
      }
      return best.q;
    }
    s.seen.clear();
    const auto add = [&](ExemplarCoord q) { cand.push_back(q); };
    for (int k = nb_start_[v]; k < nb_start_[v + 1]; ++k) {
      const Neighbour& nb = nb_[k];
      detail::tryNeighbourCandidates(index_.get(), old[nb.vertex], nb.ex, nb.ey, nb.fx, nb.fy,
                                     !o_.scale.empty(), interior(), s.seen, add);
    }
    // The non-coherent fallback (kd-tree over PCA-reduced neighbourhoods), when
    // the whole neighbourhood is known.
    if (index_ &&
        std::all_of(s.mask.begin(), s.mask.begin() + fine_count_, [](char m) { return m != 0; }))
      add(index_->nearest(n));
    for (int k = 0; k < o_.random_candidates; ++k) add(randomCoord(pass, v, k + 1));
    detail::offerCandidates(ex_, coarse_, s.terms, n, cand.data(), cand.size(), best);
    return best.q;
  }

  /// A scalar that grows along the field: breadth first from the lowest
  /// vertex of each component, each vertex the mean over its visited
  /// neighbours of their value plus the edge projected on the field.
  std::vector<double> sweepValue() const {
    std::vector<double> s(n_, 0.0);
    std::vector<char> seen(n_, 0);
    std::vector<int> queue;
    queue.reserve(n_);
    for (int root = 0; root < n_; ++root) {
      if (seen[root]) continue;
      seen[root] = 1;
      queue.push_back(root);
      for (size_t qi = queue.size() - 1; qi < queue.size(); ++qi) {
        const int v = queue[qi];
        for (int h : m_.outgoing(v)) {
          const int w = m_.head(h);
          if (seen[w]) continue;
          seen[w] = 1;
          double sum = 0;
          int cnt = 0;
          for (int g : m_.outgoing(w)) {
            const int p = m_.head(g);
            if (!seen[p] || p == w) continue;
            const Vec3 d = lv_.direction[p] + lv_.direction[w];
            const double dn = d.norm();
            sum += s[p] + (dn > 0 ? (m_.position(w) - m_.position(p)).dot(d / dn) : 0.0);
            ++cnt;
          }
          s[w] = cnt ? sum / cnt : s[v];
          queue.push_back(w);
        }
      }
    }
    return s;
  }

  void sweep(std::vector<ExemplarCoord>& coords) {
    const std::vector<double> s = sweepValue();
    std::vector<int> order(n_);
    for (int v = 0; v < n_; ++v) order[v] = v;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return s[a] < s[b] || (s[a] == s[b] && a < b); });
    known_.assign(n_, 0);
    refresh(coords);
    const double smin = n_ ? s[order[0]] : 0;
    std::vector<ExemplarCoord> next = coords;
    size_t b = 0;
    while (b < order.size()) {
      const long long band = static_cast<long long>(std::floor((s[order[b]] - smin) / lv_.spacing));
      size_t e = b + 1;
      while (e < order.size() &&
             static_cast<long long>(std::floor((s[order[e]] - smin) / lv_.spacing)) == band)
        ++e;
      parallelChunks(
          static_cast<long long>(e - b), o_.threads,
          [&](long long i0, long long i1, int) {
            Scratch scr = scratch();
            for (long long i = i0; i < i1 && !cancelRequested(o_.cancel); ++i) {
              const int v = order[b + i];
              next[v] = solve(v, coords, 0, scr);
            }
          },
          exhaustive_ ? 4 : 32);
      throwIfCancelled(o_.cancel, "texsynth");
      const int c = ex_.c;
      for (size_t i = b; i < e; ++i) {
        const int v = order[i];
        coords[v] = next[v];
        const float* px = ex_.at(coords[v].x, coords[v].y);
        std::copy(px, px + c, &colour_[static_cast<size_t>(v) * c]);
        known_[v] = 1;
      }
      b = e;
    }
  }

  void refine(std::vector<ExemplarCoord>& coords, int pass) {
    known_.assign(n_, 1);
    refresh(coords);
    const std::vector<ExemplarCoord> old = coords;
    parallelChunks(
        n_, o_.threads,
        [&](long long b, long long e, int) {
          Scratch scr = scratch();
          for (long long v = b; v < e && !cancelRequested(o_.cancel); ++v)
            coords[v] = solve(static_cast<int>(v), old, pass, scr);
        },
        exhaustive_ ? 4 : 64);
    throwIfCancelled(o_.cancel, "texsynth");
  }

  const SurfaceLevel& lv_;
  const Mesh& m_;
  const Level& ex_;
  const Level* coarse_;
  std::vector<float> coarse_colour_;
  const SurfaceSynthesisOptions& o_;
  int level_;
  bool exhaustive_;
  int side_, r_, fine_count_, rc_, coarse_count_;
  int n_ = 0;
  int lo_x_ = 0, hi_x_ = 0, lo_y_ = 0, hi_y_ = 0;
  std::vector<Sample> samples_;
  std::vector<int> nb_start_;
  std::vector<Neighbour> nb_;
  std::vector<float> colour_;
  std::vector<char> known_;
  std::unique_ptr<detail::NeighbourhoodIndex> index_;
};

}  // namespace

SurfaceSynthesis synthesizeSurface(const Image& exemplar, const VectorField& field,
                                   const SurfaceSynthesisOptions& o) {
  checkSynthesisOptions(o, 0, exemplar.channels);
  const int K = o.neighborhood;
  if (o.levels < 1 || o.levels > 6) throw InvalidInputError("--levels must be 1 to 6");
  const int min_side = 2 * K + 2;
  if (std::min(exemplar.width, exemplar.height) >> (o.levels - 1) < min_side)
    throw InvalidInputError("exemplar is " + std::to_string(exemplar.width) + "x" +
                            std::to_string(exemplar.height) + ", too small for " +
                            std::to_string(o.levels) + " levels with a " + std::to_string(K) + "x" +
                            std::to_string(K) + " neighbourhood (needs at least " +
                            std::to_string(min_side << (o.levels - 1)) + " pixels a side)");

  SurfaceHierarchyOptions ho;
  ho.levels = o.levels;
  ho.points = o.points;
  ho.scale = o.scale;
  ho.threads = o.threads;
  const std::vector<SurfaceLevel> hier = buildSurfaceHierarchy(field, ho);
  const int L = static_cast<int>(hier.size());
  std::vector<Level> ex(1);
  ex[0].w = exemplar.width;
  ex[0].h = exemplar.height;
  ex[0].c = exemplar.channels;
  ex[0].px = exemplar.pixels;
  while (static_cast<int>(ex.size()) < L) ex.push_back(detail::downsample(ex.back()));

  SurfaceSynthesis out;
  out.levels = L;
  out.channels = exemplar.channels;
  std::vector<ExemplarCoord> coords;
  std::vector<float> coarse_colour;  // the coarser level's colours per its vertex
  const int c = exemplar.channels;
  for (int li = 0; li < L; ++li) {
    const SurfaceLevel& lv = hier[li];
    const int e = L - 1 - li;  // exemplar level
    const Mesh& m = *lv.mesh;
    const int n = m.numVertices();
    out.level_vertices.push_back(n);
    std::vector<float> up;
    if (li > 0) {
      // The subdivision stencil: old vertices keep their colour, an edge
      // midpoint takes the mean of its edge's ends.
      const Mesh& cm = *hier[li - 1].mesh;
      const int nc = cm.numVertices();
      up.assign(static_cast<size_t>(n) * c, 0.f);
      for (int v = 0; v < n; ++v) {
        if (v < nc) {
          std::copy(&coarse_colour[static_cast<size_t>(v) * c],
                    &coarse_colour[static_cast<size_t>(v) * c] + c,
                    &up[static_cast<size_t>(v) * c]);
        } else {
          const int h = cm.edgeHalfedge(v - nc);
          const int a = cm.tail(h), b = cm.head(h);
          for (int k = 0; k < c; ++k)
            up[static_cast<size_t>(v) * c + k] =
                0.5f * (coarse_colour[static_cast<size_t>(a) * c + k] +
                        coarse_colour[static_cast<size_t>(b) * c + k]);
        }
      }
    }
    const bool exhaustive = o.exact || li == 0;
    SurfaceLevelSolver solver(lv, ex[e], li > 0 ? &ex[e + 1] : nullptr, std::move(up), o, li,
                              exhaustive);
    std::vector<ExemplarCoord> next(n);
    if (li > 0) {
      // Upsampled coordinates: an old vertex doubles its coordinate, an edge
      // midpoint takes its first end's, doubled, moved by the midpoint's
      // offset in its own exemplar frame.
      const Mesh& cm = *hier[li - 1].mesh;
      const int nc = cm.numVertices();
      for (int v = 0; v < n; ++v) {
        if (v < nc) {
          next[v] = solver.clampCoord(2 * coords[v].x, 2 * coords[v].y);
          continue;
        }
        const int a = cm.tail(cm.edgeHalfedge(v - nc));
        ExemplarCoord q = solver.clampCoord(2 * coords[a].x, 2 * coords[a].y);
        for (int k = solver.neighbourStart(v); k < solver.neighbourEnd(v); ++k)
          if (solver.neighbour(k).vertex == a)
            q = solver.clampCoord(2 * coords[a].x - solver.neighbour(k).ex,
                                  2 * coords[a].y - solver.neighbour(k).ey);
        next[v] = q;
      }
    }
    solver.run(next, [&](double f) {
      report(o.progress, (li + f) / L, "level " + std::to_string(li + 1) + "/" + std::to_string(L));
    });
    coords = std::move(next);
    coarse_colour = solver.colours();
    if (li == L - 1) out.mean_error = solver.meanError(coords);
  }
  out.mesh = hier.back().mesh;
  out.angle = hier.back().angle;
  out.coords = std::move(coords);
  out.colors.resize(out.coords.size() * c);
  for (size_t v = 0; v < out.coords.size(); ++v) {
    const float* px = ex[0].at(out.coords[v].x, out.coords[v].y);
    std::copy(px, px + c, &out.colors[v * c]);
  }
  return out;
}

}  // namespace vfd::texsynth
