#include "vfd/render/vertex_color_picture.hpp"

#include <algorithm>
#include <string>

#include "vfd/core/utilities/errors.hpp"

namespace vfd {

Image vertexColorPicture(const Mesh& mesh, const std::vector<Vec3>& colors,
                         const VertexColorPictureOptions& o) {
  if (colors.size() != static_cast<size_t>(mesh.numVertices()))
    throw InvalidInputError("vertex colour picture: " + std::to_string(colors.size()) +
                            " colours for " + std::to_string(mesh.numVertices()) + " vertices");
  const Camera cam = makeCamera(mesh, o.width, o.height, o.camera);
  const GBuffer g = rasterize(mesh, cam, o.threads);
  Image img(o.width, o.height, 3);
  const Vec3 light = (-cam.forward + 0.5 * cam.up + 0.3 * cam.right).normalized();
  const size_t n = static_cast<size_t>(o.width) * o.height;
  for (size_t k = 0; k < n; ++k) {
    float* px = &img.pixels[k * 3];
    if (g.face[k] < 0) {
      px[0] = px[1] = px[2] = o.background;
      continue;
    }
    const Eigen::Vector3i& t = mesh.face(g.face[k]);
    const Vec3 col =
        g.bary[k][0] * colors[t[0]] + g.bary[k][1] * colors[t[1]] + g.bary[k][2] * colors[t[2]];
    const double shade = o.ambient + (1 - o.ambient) * std::max(0.0, g.normal[k].dot(light));
    for (int ch = 0; ch < 3; ++ch)
      px[ch] = static_cast<float>(std::clamp(col[ch] * shade, 0.0, 1.0));
  }
  return img;
}

}  // namespace vfd
