#include "vfd/hatching/feature_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vfd {

std::vector<float> featureLines(const GBuffer& g, const FeatureLineOptions& o) {
  const int W = g.width, H = g.height;
  const size_t n = static_cast<size_t>(W) * H;
  std::vector<std::uint8_t> edge(n, 0);
  const double cos_crease = std::cos(o.crease_angle);
  for (int y = 0; y < H; ++y)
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
  std::vector<float> out(n, 0.0f);
  const double r = std::max(0.5, o.radius);
  const int reach = static_cast<int>(std::ceil(r));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t k = static_cast<size_t>(y) * W + x;
      if (!edge[k]) continue;
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
          const size_t q = static_cast<size_t>(qy) * W + qx;
          if (g.face[q] < 0) continue;
          // Anti-aliased disk of radius r about the edge pixel.
          const double cover = std::clamp(r + 0.5 - std::hypot(dx, dy), 0.0, 1.0);
          out[q] = std::max(out[q], static_cast<float>(cover));
        }
    }
  return out;
}

}  // namespace vfd
