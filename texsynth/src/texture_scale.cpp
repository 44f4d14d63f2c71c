#include "vfd/texsynth/texture_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/geodesic_fmm.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd::texsynth {

namespace {

void checkScaleOptions(const TextureScaleOptions& o) {
  if (!(o.min_scale > 0) || !(o.min_scale <= o.max_scale) || !std::isfinite(o.max_scale))
    throw InvalidInputError("texture scale clamp [" + std::to_string(o.min_scale) + ", " +
                            std::to_string(o.max_scale) + "] must satisfy 0 < min <= max");
}

/// An element's magnitude: |V0| for a regular element, sqrt(|det M|) for a
/// singular one (k sqrt(scale.x scale.y)).
double elementMagnitude(const BasisField& b) {
  if (b.type == ElementType::Regular) return b.vector.norm();
  const Mat2& M = b.matrix;
  return std::sqrt(std::abs(M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0)));
}

/// Geometric mean of the magnitudes (1 for none).
double referenceMagnitude(const std::vector<double>& magnitudes) {
  if (magnitudes.empty()) return 1.0;
  double s = 0;
  for (double m : magnitudes) s += std::log(m);
  return std::exp(s / static_cast<double>(magnitudes.size()));
}

/// The clamped, normalised weighted mean at one point from each element's
/// decay exponent d rho^2 (infinite: the element does not reach it).
double blendScale(const double* exponent, const std::vector<double>& magnitudes, double reference,
                  const TextureScaleOptions& o) {
  double lo = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < magnitudes.size(); ++i) lo = std::min(lo, exponent[i]);
  if (!std::isfinite(lo)) return std::clamp(1.0, o.min_scale, o.max_scale);
  double sw = 0, sm = 0;
  for (size_t i = 0; i < magnitudes.size(); ++i) {
    const double w = std::exp(-(exponent[i] - lo));  // the largest weight is 1
    sw += w;
    sm += w * magnitudes[i];
  }
  return std::clamp(sm / sw / reference, o.min_scale, o.max_scale);
}

}  // namespace

std::vector<float> planarElementScale(const DesignedField& designed, int width, int height,
                                      const TextureScaleOptions& o) {
  checkScaleOptions(o);
  if (width < 1 || height < 1)
    throw InvalidInputError("texture scale grid " + std::to_string(width) + "x" +
                            std::to_string(height) + " is not positive");
  const std::vector<BasisField>& basis = designed.basis;
  std::vector<double> magnitudes;
  for (const BasisField& b : basis) magnitudes.push_back(elementMagnitude(b));
  const double reference = referenceMagnitude(magnitudes);
  std::vector<float> out(static_cast<size_t>(width) * height, 1.0f);
  if (basis.empty()) return out;
  const double sx = designed.size.x() / width, sy = designed.size.y() / height;
  parallelChunks(
      height, o.threads,
      [&](long long j0, long long j1, int) {
        std::vector<double> exponent(basis.size());
        for (long long j = j0; j < j1; ++j)
          for (int i = 0; i < width; ++i) {
            const Vec2 p = designed.frame.toLocal(Vec3((i + 0.5) * sx, (j + 0.5) * sy, 0));
            for (size_t e = 0; e < basis.size(); ++e)
              exponent[e] = basis[e].decay * (p - basis[e].center).squaredNorm();
            out[static_cast<size_t>(j) * width + i] =
                static_cast<float>(blendScale(exponent.data(), magnitudes, reference, o));
          }
      },
      8);
  return out;
}

std::vector<double> meshElementScale(const Design& design, const DesignedField& designed,
                                     const TextureScaleOptions& o) {
  checkScaleOptions(o);
  if (design.domain.kind != Domain::Kind::Mesh || !designed.mesh)
    throw InvalidInputError("meshElementScale: the design is not on a mesh");
  const Mesh& m = *designed.mesh;
  const int n = m.numVertices();
  const size_t ne = design.elements.size();
  std::vector<double> magnitudes;
  std::vector<SurfacePoint> at;
  std::vector<double> decay;
  for (const Element& el : design.elements) {
    at.push_back(closestSurfacePoint(m, el.at));
    decay.push_back(el.decay ? *el.decay : designed.decay);
    const Vec2 vec = el.type == ElementType::Regular ? projectToFace(m, at.back().face, el.vector)
                                                     : Vec2::Zero();
    magnitudes.push_back(elementMagnitude(makeBasisField(el, Vec2::Zero(), vec, decay.back())));
  }
  const double reference = referenceMagnitude(magnitudes);
  if (ne == 0) return std::vector<double>(n, std::clamp(1.0, o.min_scale, o.max_scale));
  // exponent[v * ne + e] = d_e rho_e(v)^2.
  std::vector<double> exponent(static_cast<size_t>(n) * ne);
  const FastMarching marching(designed.mesh);
  parallelChunks(
      static_cast<long long>(ne), o.threads,
      [&](long long e0, long long e1, int) {
        for (long long e = e0; e < e1; ++e) {
          const std::vector<double> rho = marching.distance(at[e]);
          for (int v = 0; v < n; ++v)
            exponent[static_cast<size_t>(v) * ne + e] =
                std::isfinite(rho[v]) ? decay[e] * rho[v] * rho[v]
                                      : std::numeric_limits<double>::infinity();
        }
      },
      1);
  std::vector<double> out(n);
  for (int v = 0; v < n; ++v)
    out[v] = blendScale(&exponent[static_cast<size_t>(v) * ne], magnitudes, reference, o);
  return out;
}

}  // namespace vfd::texsynth
