#include "vfd/hatching/ibfv.hpp"

#include <algorithm>
#include <barrier>
#include <cmath>
#include <string>
#include <thread>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/hash.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

void checkOptions(const IbfvOptions& o) {
  auto bad = [](const std::string& what) { throw InvalidInputError("ibfv: " + what); };
  if (!(o.alpha > 0 && o.alpha <= 1))
    bad("alpha " + std::to_string(o.alpha) + " must lie in (0, 1]");
  if (!(o.step >= 0 && o.step <= 64))
    bad("step " + std::to_string(o.step) + " must lie in [0, 64]");
  if (!(o.noise_cell > 0)) bad("noise cell " + std::to_string(o.noise_cell) + " must be positive");
  if (o.patterns < 2) bad("patterns " + std::to_string(o.patterns) + " must be at least 2");
  if (!(o.depth_tolerance > 0)) bad("depth tolerance must be positive");
}

/// Median of the projected field's length over covered pixels (0 if none).
double medianLength(const GBuffer& g) {
  std::vector<double> len;
  len.reserve(g.face.size() / 2);
  for (size_t k = 0; k < g.face.size(); ++k)
    if (g.face[k] >= 0) len.push_back(g.field[k].norm());
  if (len.empty()) return 0.0;
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  return len[len.size() / 2];
}

/// Runs of covered pixels along rows.
std::vector<AdvectionMap::Run> coveredRuns(const GBuffer& g) {
  std::vector<AdvectionMap::Run> runs;
  std::int32_t count = 0;
  for (int y = 0; y < g.height; ++y) {
    const int* row = &g.face[static_cast<size_t>(y) * g.width];
    for (int x = 0; x < g.width;) {
      if (row[x] < 0) {
        ++x;
        continue;
      }
      AdvectionMap::Run r;
      r.y = y;
      r.x0 = x;
      while (x < g.width && row[x] >= 0) ++x;
      r.x1 = x;
      r.first = count;
      count += r.x1 - r.x0;
      runs.push_back(r);
    }
  }
  return runs;
}

/// Calls fn(run, x, entry index) for covered pixels [begin, end) in run order.
template <class Fn>
void forPixels(const std::vector<AdvectionMap::Run>& runs, std::int64_t begin, std::int64_t end,
               Fn&& fn) {
  auto it =
      std::upper_bound(runs.begin(), runs.end(), begin,
                       [](std::int64_t v, const AdvectionMap::Run& r) { return v < r.first; });
  if (it != runs.begin()) --it;
  for (; it != runs.end() && it->first < end; ++it) {
    const std::int64_t lo = std::max<std::int64_t>(begin, it->first);
    const std::int64_t hi = std::min<std::int64_t>(end, it->first + (it->x1 - it->x0));
    for (std::int64_t i = lo; i < hi; ++i) fn(*it, static_cast<int>(it->x0 + (i - it->first)), i);
  }
}

}  // namespace

AdvectionMap advectionMap(const GBuffer& g, double direction, const IbfvOptions& o) {
  checkOptions(o);
  if (g.field.size() != g.face.size())
    throw InvalidInputError("ibfv: the G-buffer has no field (rasterize with the field)");
  AdvectionMap map;
  map.width = g.width;
  map.height = g.height;
  map.runs = coveredRuns(g);
  const std::int64_t n =
      map.runs.empty() ? 0 : map.runs.back().first + (map.runs.back().x1 - map.runs.back().x0);
  map.entries.resize(static_cast<size_t>(n));
  const double slow = std::max(1e-300, o.slow_share * medianLength(g));
  const int W = g.width, H = g.height;
  parallelChunks(n, o.threads, [&](long long b, long long e, int) {
    forPixels(map.runs, b, e, [&](const AdvectionMap::Run& r, int x, std::int64_t i) {
      const size_t k = static_cast<size_t>(r.y) * W + x;
      const Vec2 v = g.field[k];
      const double len = v.norm();
      // Unit direction, slowed down where the field vanishes.
      const Vec2 d = len >= slow ? Vec2(v / len) : Vec2(v / slow);
      // Source of the backward map: the texture at x comes from x - d.
      const double sx = x + 0.5 - direction * o.step * d.x() - 0.5;
      const double sy = r.y + 0.5 - direction * o.step * d.y() - 0.5;
      const double fx0 = std::floor(sx), fy0 = std::floor(sy);
      const int x0 = static_cast<int>(fx0), y0 = static_cast<int>(fy0);
      const double fx = sx - fx0, fy = sy - fy0;
      double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
      const int cx[4] = {x0, x0 + 1, x0, x0 + 1}, cy[4] = {y0, y0, y0 + 1, y0 + 1};
      const double z = g.depth[k], tol = o.depth_tolerance * z;
      double sum = 0;
      for (int c = 0; c < 4; ++c) {
        const bool inside = cx[c] >= 0 && cy[c] >= 0 && cx[c] < W && cy[c] < H;
        const size_t kc = inside ? static_cast<size_t>(cy[c]) * W + cx[c] : 0;
        if (!inside || g.face[kc] < 0 || std::abs(g.depth[kc] - z) > tol) w[c] = 0;
        sum += w[c];
      }
      AdvectionMap::Entry& en = map.entries[static_cast<size_t>(i)];
      if (sum < 1e-6) {  // re-seeded: the pixel keeps only its own noise
        en.w = {255, 0, 0, 0};
        return;
      }
      en.dx = static_cast<std::int8_t>(x0 - x);
      en.dy = static_cast<std::int8_t>(y0 - r.y);
      // Weights in 1/255 summing to exactly 255 (the largest takes the rest).
      int q[4], total = 0, largest = 0;
      for (int c = 0; c < 4; ++c) {
        q[c] = static_cast<int>(std::lround(255.0 * w[c] / sum));
        total += q[c];
        if (w[c] > w[largest]) largest = c;
      }
      q[largest] += 255 - total;
      for (int c = 0; c < 4; ++c) en.w[c] = static_cast<std::uint8_t>(q[c]);
    });
  });
  return map;
}

IbfvTexture::IbfvTexture(const AdvectionMap& map, const IbfvOptions& options)
    : map_(&map), options_(options) {
  checkOptions(options);
  const size_t padded = static_cast<size_t>(map.width + 2) * (map.height + 2);
  a_.assign(padded, 0.0f);
  b_.assign(padded, 0.0f);
  phase_.resize(map.size());
  const int Wp = map.width + 2;
  const double cell = options.noise_cell;
  for (const AdvectionMap::Run& r : map.runs) {
    const auto cy = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(r.y / cell)));
    for (int x = r.x0; x < r.x1; ++x) {
      const auto cx = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(x / cell)));
      const std::uint8_t ph = static_cast<std::uint8_t>(
          lowbiasHash(lowbiasHash(cx * 0x9E3779B1U ^ options.seed) ^ (cy * 0x85EBCA77U)) >> 24);
      const size_t i = static_cast<size_t>(r.first + (x - r.x0));
      phase_[i] = ph;
      a_[static_cast<size_t>(r.y + 1) * Wp + x + 1] = (ph & 128) ? 1.0f : 0.0f;
    }
  }
}

void IbfvTexture::advance(int steps) {
  if (steps <= 0) return;
  const AdvectionMap& map = *map_;
  const std::int64_t n = static_cast<std::int64_t>(map.size());
  const int Wp = map.width + 2;
  const float alpha = static_cast<float>(options_.alpha);
  const float keep = static_cast<float>((1.0 - options_.alpha) / 255.0);
  const int patterns = options_.patterns;
  const int workers = chunkWorkers(n, options_.threads, 16384);
  // The cancel flag is read once per step, by the barrier's completion (which
  // runs before any worker is released), so every worker stops after the same
  // step and none waits at a barrier the others have left.
  bool stopped = false;
  auto pollCancel = [&]() noexcept { stopped = cancelRequested(options_.cancel); };
  std::barrier sync(workers, pollCancel);
  const AdvectionMap::Entry* entries = map.entries.data();
  const std::uint8_t* phase = phase_.data();
  auto work = [&](std::int64_t begin, std::int64_t end) {
    // First run touching [begin, end).
    auto first =
        std::upper_bound(map.runs.begin(), map.runs.end(), begin,
                         [](std::int64_t v, const AdvectionMap::Run& r) { return v < r.first; });
    if (first != map.runs.begin()) --first;
    for (int s = 0; s < steps; ++s) {
      const int t = time_ + s + 1;
      const std::uint32_t shift =
          static_cast<std::uint32_t>((static_cast<std::int64_t>(t) * 256) / patterns);
      const float* src = (s % 2 == 0) ? a_.data() : b_.data();
      float* dst = (s % 2 == 0) ? b_.data() : a_.data();
      for (auto it = first; it != map.runs.end() && it->first < end; ++it) {
        const std::int64_t lo = std::max<std::int64_t>(begin, it->first);
        const std::int64_t hi = std::min<std::int64_t>(end, it->first + (it->x1 - it->x0));
        const std::int64_t row = static_cast<std::int64_t>(it->y + 1) * Wp + 1 + it->x0 - it->first;
        for (std::int64_t i = lo; i < hi; ++i) {
          const AdvectionMap::Entry& e = entries[i];
          const std::int64_t at = row + i;
          const float noise = static_cast<float>(((phase[i] + shift) >> 7) & 1U);
          const std::int64_t q = at + e.dx + static_cast<std::int64_t>(e.dy) * Wp;
          const float gathered = static_cast<float>(e.w[0]) * src[q] +
                                 static_cast<float>(e.w[1]) * src[q + 1] +
                                 static_cast<float>(e.w[2]) * src[q + Wp] +
                                 static_cast<float>(e.w[3]) * src[q + Wp + 1];
          dst[at] = keep * gathered + alpha * noise;
        }
      }
      if (workers > 1)
        sync.arrive_and_wait();
      else
        pollCancel();
      if (stopped) return;
    }
  };
  if (workers <= 1) {
    work(0, n);
  } else {
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w)
      pool.emplace_back([&, w] { work(n * w / workers, n * (w + 1) / workers); });
    work(0, n / workers);
    for (auto& th : pool) th.join();
  }
  if (stopped) throw CancelledError("ibfv: cancelled");
  if (steps % 2 == 1) std::swap(a_, b_);
  time_ += steps;
}

std::vector<float> IbfvTexture::texture() const {
  const AdvectionMap& map = *map_;
  std::vector<float> out(static_cast<size_t>(map.width) * map.height, 0.0f);
  const int Wp = map.width + 2;
  for (const AdvectionMap::Run& r : map.runs)
    for (int x = r.x0; x < r.x1; ++x)
      out[static_cast<size_t>(r.y) * map.width + x] = a_[static_cast<size_t>(r.y + 1) * Wp + x + 1];
  return out;
}

std::vector<float> ibfvStill(const AdvectionMap& forward, const AdvectionMap& backward, int steps,
                             const IbfvOptions& options,
                             const std::function<void(double)>& progress) {
  // The two directions are independent: with two or more workers each runs
  // on its own half of them (no barrier between the two), and each texture
  // is the same for any thread count.
  const int workers = resolveThreads(options.threads);
  IbfvOptions half = options;
  half.threads = std::max(1, workers / 2);
  IbfvTexture f(forward, half), b(backward, half);
  // Worker 0 (this thread) advances f, worker 1 b; one worker runs both. A
  // CancelledError of either reaches the caller after both have stopped. With
  // a progress callback the steps run in slices (the same texture: a slice
  // continues the time and the buffers of the last).
  const int slice = progress ? kIbfvProgressSteps : std::max(steps, 1);
  for (int done = 0; done < steps; done += slice) {
    const int now = std::min(slice, steps - done);
    parallelChunks(
        2, std::min(workers, 2),
        [&](long long begin, long long end, int) {
          for (long long k = begin; k < end; ++k) (k == 0 ? f : b).advance(now);
        },
        1);
    if (progress) progress(static_cast<double>(done + now) / steps);
  }
  if (forward.width != backward.width || forward.height != backward.height)
    throw InvalidInputError("ibfv: the two maps are of different pictures");
  // Off the surface both textures hold 0 (their border and uncovered pixels
  // are never written), so the mean is taken over every pixel.
  const int W = forward.width, H = forward.height, Wp = W + 2;
  std::vector<float> out(static_cast<size_t>(W) * H);
  const std::vector<float>& fa = f.values();
  const std::vector<float>& ba = b.values();
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t p = static_cast<size_t>(y + 1) * Wp + x + 1;
      out[static_cast<size_t>(y) * W + x] = 0.5f * (fa[p] + ba[p]);
    }
  return out;
}

std::vector<float> ibfvStill(const GBuffer& g, int steps, const IbfvOptions& options) {
  return ibfvStill(advectionMap(g, 1.0, options), advectionMap(g, -1.0, options), steps, options);
}

}  // namespace vfd
