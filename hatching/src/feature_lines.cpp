#include "vfd/hatching/feature_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

std::vector<float> featureLines(const GBuffer& g, const FeatureLineOptions& o) {
  const int W = g.width, H = g.height;
  const size_t n = static_cast<size_t>(W) * H;
  std::vector<std::uint8_t> edge(n, 0);
  const double cos_crease = std::cos(o.crease_angle);
  parallelChunks(
      H, o.threads,
      [&](long long y0, long long y1, int) {
        for (int y = static_cast<int>(y0); y < y1; ++y)
          for (int x = 0; x < W; ++x) {
            const size_t k = static_cast<size_t>(y) * W + x;
            if (g.face[k] < 0) continue;
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int c = 0; c < 4 && !edge[k]; ++c) {
              // The surface running off the picture is no line.
              if (nx[c] < 0 || ny[c] < 0 || nx[c] >= W || ny[c] >= H) continue;
              const size_t kn = static_cast<size_t>(ny[c]) * W + nx[c];
              if (g.face[kn] < 0 || g.depth[kn] - g.depth[k] > o.depth_jump * g.depth[k] ||
                  (g.face[kn] != g.face[k] && g.normal[kn].dot(g.normal[k]) < cos_crease))
                edge[k] = 1;
            }
          }
      },
      16);
  // Each covered pixel takes the largest coverage of an anti-aliased disk of
  // radius r about any edge pixel near it.
  const double r = std::max(0.5, o.radius);
  const int reach = static_cast<int>(std::ceil(r));
  const int side = 2 * reach + 1;
  std::vector<float> disk(static_cast<size_t>(side) * side);
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      disk[static_cast<size_t>(dy + reach) * side + dx + reach] =
          static_cast<float>(std::clamp(r + 0.5 - std::hypot(dx, dy), 0.0, 1.0));
  std::vector<float> out(n, 0.0f);
  parallelChunks(
      H, o.threads,
      [&](long long y0, long long y1, int) {
        for (int y = static_cast<int>(y0); y < y1; ++y)
          for (int x = 0; x < W; ++x) {
            const size_t q = static_cast<size_t>(y) * W + x;
            if (g.face[q] < 0) continue;
            float best = 0.0f;
            for (int dy = -reach; dy <= reach; ++dy) {
              const int ey = y + dy;
              if (ey < 0 || ey >= H) continue;
              for (int dx = -reach; dx <= reach; ++dx) {
                const int ex = x + dx;
                if (ex < 0 || ex >= W || !edge[static_cast<size_t>(ey) * W + ex]) continue;
                // The edge pixel is at (-dx, -dy) from q's point of view: the
                // disk is symmetric.
                best = std::max(best, disk[static_cast<size_t>(dy + reach) * side + dx + reach]);
              }
            }
            out[q] = best;
          }
      },
      16);
  return out;
}

}  // namespace vfd
