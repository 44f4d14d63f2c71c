#include "vfd/hatching/plane_hatching.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

/// Pixels a streak reaches back along the flow: IBFV weighs the noise of k
/// steps ago by (1 - alpha)^k; past 5 % it no longer shows. The still and the
/// frames' warm-up advect `steps` steps, so no history is longer than that.
int streakReach(const HatchStyle& style, int steps) {
  const double a = std::clamp(style.alpha, 1e-6, 1.0);
  const double k = a >= 1.0 ? 1.0 : std::ceil(std::log(0.05) / std::log1p(-a));
  return static_cast<int>(std::ceil(std::abs(style.step) * std::min<double>(steps, k))) + 2;
}

/// Pixel centres i + 0.5 with from <= i + 0.5 < to.
void centresWithin(double from, double to, int& first, int& end) {
  first = static_cast<int>(std::ceil(from - 0.5));
  end = static_cast<int>(std::ceil(to - 0.5));
}

}  // namespace

struct PlaneHatcher::State {
  HatchOptions options;
  int margin = 0;
  PixelRect plane;
  std::unique_ptr<Hatcher> hatcher;

  /// The plane's part of a hatching of the padded grid, rows flipped to the
  /// document's y down; pixels beyond the plane are the paper.
  Image crop(const Image& padded) const {
    const int W = options.width, H = options.height;
    Image out(W, H, padded.channels, padded.encoding);
    const Rgb paper = options.style.paper;
    for (int y = 0; y < H; ++y) {
      const int py = padded.height - 1 - (y + margin);
      for (int x = 0; x < W; ++x) {
        float* o = &out.pixels[(static_cast<size_t>(y) * W + x) * out.channels];
        if (x < plane.x0 || x >= plane.x1 || y < plane.y0 || y >= plane.y1) {
          o[0] = paper.r;
          o[1] = paper.g;
          o[2] = paper.b;
          continue;
        }
        const float* p =
            &padded.pixels[(static_cast<size_t>(py) * padded.width + x + margin) * padded.channels];
        std::copy_n(p, out.channels, o);
      }
    }
    return out;
  }
};

PlaneHatcher::PlaneHatcher(const VectorField& field, const HatchOptions& o)
    : s_(std::make_unique<State>()) {
  const Mesh& mesh = field.mesh();
  const Eigen::Vector2i cells = mesh.gridCells();
  if (cells.x() <= 0 || cells.y() <= 0)
    throw InvalidInputError("hatch: a flat hatching needs a plane or photo domain (a plane grid)");
  if (o.width <= 0 || o.height <= 0)
    throw InvalidInputError("hatch: size " + std::to_string(o.width) + "x" +
                            std::to_string(o.height) + " must be positive");
  if (o.steps < 0)
    throw InvalidInputError("hatch: steps " + std::to_string(o.steps) + " must not be negative");
  State& s = *s_;
  s.options = o;
  const int nx = cells.x(), ny = cells.y();
  const double w = mesh.bboxMax().x() - mesh.bboxMin().x();
  const double h = mesh.bboxMax().y() - mesh.bboxMin().y();
  const double cw = w / nx, ch = h / ny;
  // The plane fitted into the picture: scale in pixels per document unit.
  const double scale = std::min(o.width / w, o.height / h);
  centresWithin(0.5 * (o.width - w * scale), 0.5 * (o.width + w * scale), s.plane.x0, s.plane.x1);
  centresWithin(0.5 * (o.height - h * scale), 0.5 * (o.height + h * scale), s.plane.y0, s.plane.y1);

  // The padded picture and the virtual cells that cover it (one more than
  // needed, so that the grid's edge lies outside the padded picture).
  s.margin = streakReach(o.style, o.steps);
  const int wp = o.width + 2 * s.margin, hp = o.height + 2 * s.margin;
  const int px = static_cast<int>(std::ceil((0.5 * wp / scale - 0.5 * w) / cw)) + 1;
  const int py = static_cast<int>(std::ceil((0.5 * hp / scale - 0.5 * h) / ch)) + 1;
  const int nxp = nx + 2 * px, nyp = ny + 2 * py;
  auto padded_mesh =
      std::make_shared<const Mesh>(makePlaneGrid(w + 2 * px * cw, h + 2 * py * ch, nxp, nyp));
  // Vertex (i, j) of the padded grid is vertex (i - px, j - py) of the plane,
  // clamped to the plane's border outside it. Both grids are makePlaneGrid's,
  // whose vertex frames are the same everywhere, so the values carry over.
  std::vector<Vec2> values(static_cast<size_t>(nxp + 1) * (nyp + 1));
  for (int j = 0; j <= nyp; ++j)
    for (int i = 0; i <= nxp; ++i) {
      const int pi = std::clamp(i - px, 0, nx), pj = std::clamp(j - py, 0, ny);
      values[static_cast<size_t>(j) * (nxp + 1) + i] = field.value(pj * (nx + 1) + pi);
    }
  const VectorField padded(std::move(padded_mesh), std::move(values));

  // Looking down -z at the padded grid's centre, which is the plane's; the
  // distance that gives `scale` pixels per unit.
  HatchOptions po = o;
  po.width = wp;
  po.height = hp;
  po.camera = CameraOptions{.azimuth = 0.0, .elevation = 0.0};
  const double focal = 0.5 * hp / std::tan(0.5 * po.camera.fov_y);
  po.camera.distance = focal / scale;
  s.hatcher = std::make_unique<Hatcher>(padded, po);
}

PlaneHatcher::~PlaneHatcher() = default;

Image PlaneHatcher::still() {
  return s_->crop(s_->hatcher->still());
}

void PlaneHatcher::frames(int count, const std::function<void(int, const Image&)>& frame) {
  s_->hatcher->frames(count, [&](int i, const Image& padded) { frame(i, s_->crop(padded)); });
}

PixelRect PlaneHatcher::plane() const {
  return s_->plane;
}

int PlaneHatcher::margin() const {
  return s_->margin;
}

Eigen::Vector2i planePictureSize(double width, double height, int longer) {
  if (!(width > 0 && height > 0) || longer <= 0)
    throw InvalidInputError("hatch: a plane's picture size needs positive sizes");
  const double other = longer * std::min(width, height) / std::max(width, height);
  const int o = std::max(1, static_cast<int>(std::lround(other)));
  return width >= height ? Eigen::Vector2i(longer, o) : Eigen::Vector2i(o, longer);
}

}  // namespace vfd
