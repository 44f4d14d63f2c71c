#include "vfd/core/field/sample_grid.hpp"

#include <algorithm>
#include <cmath>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

// Does the mesh have makePlaneGrid's exact layout for nx x ny cells?
bool matchesPlaneGrid(const Mesh& m, int nx, int ny, double w, double h, const Vec3& lo) {
  if (m.numVertices() != (nx + 1) * (ny + 1) || m.numFaces() != 2 * nx * ny) return false;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Vec3& p = m.position(j * (nx + 1) + i);
      if (p.x() != lo.x() + w * i / nx || p.y() != lo.y() + h * j / ny) return false;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      const int f = 2 * (j * nx + i);
      if (m.face(f) != Eigen::Vector3i(v00, v01, v10) ||
          m.face(f + 1) != Eigen::Vector3i(v10, v01, v11))
        return false;
    }
  return true;
}

}  // namespace

PlanarLocator::PlanarLocator(const Mesh& mesh) : mesh_(mesh) {
  if (!mesh.isPlanar())
    throw InvalidInputError("sampleFieldGrid: the mesh is not a planar (z = 0) domain");
  const Vec3 lo = mesh.bboxMin(), hi = mesh.bboxMax();
  x0_ = lo.x();
  y0_ = lo.y();
  const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
  // makePlaneGrid: vertex 1 is (w / nx, 0); vertex nx + 1 starts the 2nd row.
  if (mesh.numVertices() >= 4 && mesh.position(0) == lo) {
    const double dx = mesh.position(1).x() - lo.x();
    if (dx > 0) {
      const int nx = static_cast<int>(std::lround(w / dx));
      const int ny =
          nx > 0 && mesh.numVertices() % (nx + 1) == 0 ? mesh.numVertices() / (nx + 1) - 1 : 0;
      if (nx > 0 && ny > 0 && matchesPlaneGrid(mesh, nx, ny, w, h, lo)) {
        grid_ = true;
        nx_ = nx;
        ny_ = ny;
        cw_ = w / nx;
        ch_ = h / ny;
        return;
      }
    }
  }
  // Uniform bins, about two faces per bin.
  const int nf = mesh.numFaces();
  const double cells = std::max(1.0, nf / 2.0);
  const double aspect = h > 0 && w > 0 ? w / h : 1.0;
  bx_ = std::max(1, static_cast<int>(std::sqrt(cells * aspect)));
  by_ = std::max(1, static_cast<int>(cells / bx_));
  cw_ = w > 0 ? w / bx_ : 1.0;
  ch_ = h > 0 ? h / by_ : 1.0;
  auto binRange = [&](int f, int& i0, int& i1, int& j0, int& j1) {
    Vec3 a = mesh.position(mesh.face(f)[0]), b = a;
    for (int c = 1; c < 3; ++c) {
      a = a.cwiseMin(mesh.position(mesh.face(f)[c]));
      b = b.cwiseMax(mesh.position(mesh.face(f)[c]));
    }
    i0 = std::clamp(static_cast<int>((a.x() - x0_) / cw_), 0, bx_ - 1);
    i1 = std::clamp(static_cast<int>((b.x() - x0_) / cw_), 0, bx_ - 1);
    j0 = std::clamp(static_cast<int>((a.y() - y0_) / ch_), 0, by_ - 1);
    j1 = std::clamp(static_cast<int>((b.y() - y0_) / ch_), 0, by_ - 1);
  };
  bin_start_.assign(static_cast<size_t>(bx_) * by_ + 1, 0);
  for (int f = 0; f < nf; ++f) {
    int i0, i1, j0, j1;
    binRange(f, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++bin_start_[static_cast<size_t>(j) * bx_ + i + 1];
  }
  for (size_t k = 1; k < bin_start_.size(); ++k) bin_start_[k] += bin_start_[k - 1];
  bin_faces_.resize(bin_start_.back());
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (int f = 0; f < nf; ++f) {
    int i0, i1, j0, j1;
    binRange(f, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) bin_faces_[fill[static_cast<size_t>(j) * bx_ + i]++] = f;
  }
}

SurfacePoint PlanarLocator::locate(double x, double y) const {
  SurfacePoint p;
  p.face = -1;
  if (grid_) {
    const double u = (x - x0_) / cw_, v = (y - y0_) / ch_;
    if (!(u >= 0 && v >= 0 && u <= nx_ && v <= ny_)) return p;
    const int i = std::min(static_cast<int>(u), nx_ - 1),
              j = std::min(static_cast<int>(v), ny_ - 1);
    const double fu = u - i, fv = v - j;
    const int f = 2 * (j * nx_ + i);
    if (fu + fv <= 1.0) {
      p.face = f;  // corners v00, v01, v10
      p.bary = Vec3(1.0 - fu - fv, fv, fu);
    } else {
      p.face = f + 1;  // corners v10, v01, v11
      p.bary = Vec3(1.0 - fv, 1.0 - fu, fu + fv - 1.0);
    }
    return p;
  }
  const int i = static_cast<int>(std::floor((x - x0_) / cw_));
  const int j = static_cast<int>(std::floor((y - y0_) / ch_));
  if (i < -1 || j < -1 || i > bx_ || j > by_) return p;
  const int ic = std::clamp(i, 0, bx_ - 1), jc = std::clamp(j, 0, by_ - 1);
  const size_t bin = static_cast<size_t>(jc) * bx_ + ic;
  double best = -1e-12;
  for (int k = bin_start_[bin]; k < bin_start_[bin + 1]; ++k) {
    const int f = bin_faces_[k];
    const Vec3& o = mesh_.position(mesh_.face(f)[0]);
    const Vec2 local = mesh_.faceFrame(f).toLocal(Vec3(x, y, 0) - o);
    const Vec3 b = barycentricOf(mesh_, f, local);
    if (b.minCoeff() >= best) {
      best = b.minCoeff();
      p.face = f;
      p.bary = b.cwiseMax(0.0) / b.cwiseMax(0.0).sum();
      if (best >= 0) break;
    }
  }
  return p;
}

FieldGrid sampleFieldGrid(const VectorField& field, int width, int height,
                          const SampleGridOptions& options) {
  if (width < 1 || height < 1)
    throw InvalidInputError("sampleFieldGrid: size " + std::to_string(width) + " x " +
                            std::to_string(height) + " is not positive");
  const Mesh& m = field.mesh();
  const PlanarLocator loc(m);
  FieldGrid grid(width, height);
  const Vec3 lo = m.bboxMin(), hi = m.bboxMax();
  const double sx = (hi.x() - lo.x()) / width, sy = (hi.y() - lo.y()) / height;
  const double px = sx > 0 ? 1.0 / sx : 1.0, py = sy > 0 ? 1.0 / sy : 1.0;
  parallelChunks(
      height, options.threads,
      [&](long long j0, long long j1, int) {
        // Consecutive pixels mostly fall in the face of the one before: in a
        // linear face (every face of a plane) the three transported corner
        // values are kept for it, and the sample is evaluateWorld's sum of
        // them, the same operations in the same order (bit-identical).
        int cached = -1;
        Vec2 corner[3];
        const Frame* frame = nullptr;
        for (long long j = j0; j < j1; ++j)
          for (int i = 0; i < width; ++i) {
            const SurfacePoint p = loc.locate(lo.x() + (i + 0.5) * sx, lo.y() + (j + 0.5) * sy);
            const size_t k = static_cast<size_t>(j) * width + i;
            if (p.face < 0) {
              grid.valid[k] = 0;
              continue;
            }
            if (p.face != cached && m.isLinearFace(p.face)) {
              cached = p.face;
              for (int c = 0; c < 3; ++c) corner[c] = field.transported(p.face, c, 0.0);
              frame = &m.faceFrame(p.face);
            }
            Vec3 w;
            if (p.face == cached) {
              Vec2 v = Vec2::Zero();
              for (int c = 0; c < 3; ++c) v += p.bary[c] * corner[c];
              w = frame->toWorld(v);
            } else {
              w = field.evaluateWorld(p);
            }
            grid.data[k] =
                Eigen::Vector2f(static_cast<float>(w.x() * px), static_cast<float>(w.y() * py));
          }
      },
      8);
  return grid;
}

}  // namespace vfd
