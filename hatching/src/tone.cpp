#include "vfd/hatching/tone.hpp"

#include <algorithm>
#include <cmath>

#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

Vec3 keyLight(const Camera& camera) {
  return (-0.45 * camera.right + 0.55 * camera.up - 0.7 * camera.forward).normalized();
}

std::vector<float> unlitAmount(const Mesh& mesh, const Camera& camera, const GBuffer& g,
                               int threads) {
  const Vec3 light = keyLight(camera);
  std::vector<float> out(g.face.size(), 0.0f);
  parallelChunks(
      static_cast<long long>(g.face.size()), threads, [&](long long b, long long e, int) {
        for (long long k = b; k < e; ++k) {
          const int f = g.face[k];
          if (f < 0) continue;
          const auto& t = mesh.face(f);
          Vec3 n = g.bary[k][0] * mesh.vertexNormal(t[0]) + g.bary[k][1] * mesh.vertexNormal(t[1]) +
                   g.bary[k][2] * mesh.vertexNormal(t[2]);
          if (n.squaredNorm() < 1e-24) n = g.normal[k];
          n.normalize();
          const Vec3 p = mesh.position(t[0]) * g.bary[k][0] + mesh.position(t[1]) * g.bary[k][1] +
                         mesh.position(t[2]) * g.bary[k][2];
          if (n.dot(camera.eye - p) < 0) n = -n;  // the side the camera sees
          out[k] = static_cast<float>(1.0 - std::clamp(n.dot(light), -1.0, 1.0));
        }
      });
  return out;
}

double toneOf(double unlit, const ToneOptions& o) {
  const double u = std::clamp(unlit / 2.0, 0.0, 1.0);
  const double a = std::pow(u, o.contrast), b = std::pow(1.0 - u, o.contrast);
  return o.lightest + (o.darkest - o.lightest) * a / (a + b);
}

}  // namespace vfd
