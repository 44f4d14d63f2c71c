#include "vfd/core/field/surface_basis.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

#include "vfd/core/field/elements.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/rotation.hpp"
#include "vfd/core/utilities/thread_limit.hpp"

namespace vfd {

namespace {

// One element's basis field at every vertex as its unweighted value (rotated
// into the vertex frame) and its decay exponent -d rho^2 (-infinity where rho
// is infinite): the weight exp(exponent) underflows to 0 beyond exponent
// -745, the pair keeps the direction.
struct BasisTerms {
  std::vector<Vec2> value;
  std::vector<double> exponent;
};

BasisTerms basisTerms(const PolarMap& map, const SurfaceElement& element, int threads) {
  if (!(element.decay >= 0.0))
    throw InvalidInputError("surface basis field: decay " + std::to_string(element.decay) +
                            " must be non-negative");
  const int n = static_cast<int>(map.radius.size());
  BasisTerms out;
  out.value.assign(n, Vec2::Zero());
  out.exponent.assign(n, -std::numeric_limits<double>::infinity());
  parallelChunks(n, threads, [&](long long lo, long long hi, int) {
    for (long long v = lo; v < hi; ++v) {
      const double rho = map.radius[v];
      if (!std::isfinite(rho)) continue;
      out.exponent[v] = -element.decay * rho * rho;
      const double th = map.angle[v];
      const Vec2 local = element.regular
                             ? Vec2(element.vector)
                             : Vec2(element.matrix * Vec2(rho * std::cos(th), rho * std::sin(th)));
      out.value[v] = Vec2(rotationMatrix(map.transport[v]) * local);
    }
  });
  return out;
}

// The sum of the elements' terms in element order (surfaceDesignField).
VectorField sumBasisTerms(std::shared_ptr<const Mesh> mesh, const std::vector<BasisTerms>& fields,
                          int threads);

}  // namespace

std::vector<Vec2> surfaceBasisField(const PolarMap& map, const SurfaceElement& element,
                                    int threads) {
  const BasisTerms t = basisTerms(map, element, threads);
  std::vector<Vec2> out(t.value.size(), Vec2::Zero());
  for (size_t v = 0; v < out.size(); ++v) {
    const double w = std::exp(t.exponent[v]);
    if (w != 0.0) out[v] = w * t.value[v];
  }
  return out;
}

VectorField surfaceDesignField(const PolarMapper& mapper,
                               const std::vector<SurfaceElement>& elements,
                               const ProgressFn& progress) {
  const Mesh& m = mapper.mesh();
  for (size_t i = 0; i < elements.size(); ++i)
    if (elements[i].at.face < 0 || elements[i].at.face >= m.numFaces())
      throw InvalidInputError("surface design: element " + std::to_string(i) + " has face " +
                              std::to_string(elements[i].at.face) + " outside [0, " +
                              std::to_string(m.numFaces()) + ")");
  // The elements' polar maps are independent (the mapper is read-only): with
  // several workers each takes whole elements, one inner thread apiece, and
  // the basis fields are summed in element order afterwards, so the sum does
  // not depend on the thread count.
  const int threads = mapper.options().threads;
  const int workers = std::min(resolveThreads(threads), static_cast<int>(elements.size()));
  std::vector<BasisTerms> fields(elements.size());
  std::mutex reporting;
  size_t finished = 0;
  std::exception_ptr failure;
  std::atomic<size_t> next{0};
  auto work = [&](int inner) {
    // Each worker's polar maps and basis fields run inline: several
    // elements at a time already use the threads.
    const ThreadCapScope cap(workers > 1 ? 1 : 0);
    for (size_t i; (i = next.fetch_add(1)) < elements.size();) {
      try {
        const SurfaceElement& e = elements[i];
        fields[i] = basisTerms(mapper.compute(e.at), e, inner);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(reporting);
        if (!failure) failure = std::current_exception();
        return;
      }
      const std::lock_guard<std::mutex> lock(reporting);
      ++finished;
      report(progress, static_cast<double>(finished) / elements.size(), "basis fields");
    }
  };
  if (workers <= 1) {
    work(threads);
  } else {
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work, 1);
    work(1);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  return sumBasisTerms(mapper.meshPtr(), fields, threads);
}

VectorField surfaceDesignField(std::shared_ptr<const Mesh> mesh,
                               const std::vector<const PolarMap*>& maps,
                               const std::vector<SurfaceElement>& elements, int threads) {
  if (!mesh) throw InvalidInputError("surface design: null mesh");
  if (maps.size() != elements.size())
    throw InvalidInputError("surface design: " + std::to_string(maps.size()) + " polar maps for " +
                            std::to_string(elements.size()) + " elements");
  std::vector<BasisTerms> fields;
  fields.reserve(elements.size());
  for (size_t i = 0; i < elements.size(); ++i) {
    if (!maps[i] || maps[i]->radius.size() != static_cast<size_t>(mesh->numVertices()))
      throw InvalidInputError("surface design: the polar map of element " + std::to_string(i) +
                              " is not one of this mesh");
    fields.push_back(basisTerms(*maps[i], elements[i], threads));
  }
  return sumBasisTerms(std::move(mesh), fields, threads);
}

namespace {

VectorField sumBasisTerms(std::shared_ptr<const Mesh> mesh, const std::vector<BasisTerms>& fields,
                          int threads) {
  const Mesh& m = *mesh;
  // Where the largest weight is at least exp(-kMaxDecayExponent) the sum is
  // the plain sum of the weighted basis fields (exactly surfaceBasisField's
  // values added in element order). Beyond, every weight may underflow (to
  // exact zeros past exp(-745), which the analysis would read as vertices
  // without direction, each a source of spurious singularities): the sum is
  // formed relative to the largest weight and held at exp(-kMaxDecayExponent)
  // times that, as evaluateBasisFields does on planes, so every vertex keeps
  // its true direction.
  std::vector<Vec2> sum(m.numVertices(), Vec2::Zero());
  parallelChunks(m.numVertices(), threads, [&](long long lo, long long hi, int) {
    for (long long v = lo; v < hi; ++v) {
      double top = -std::numeric_limits<double>::infinity();
      for (const BasisTerms& t : fields) top = std::max(top, t.exponent[v]);
      if (top == -std::numeric_limits<double>::infinity()) continue;
      Vec2 s = Vec2::Zero();
      if (top >= -kMaxDecayExponent) {
        for (const BasisTerms& t : fields) {
          const double w = std::exp(t.exponent[v]);
          if (w != 0.0) s += w * t.value[v];
        }
      } else {
        for (const BasisTerms& t : fields) s += std::exp(t.exponent[v] - top) * t.value[v];
        s *= std::exp(-kMaxDecayExponent);
      }
      sum[v] = s;
    }
  });
  return VectorField(std::move(mesh), std::move(sum));
}

}  // namespace

namespace {
// Closest point to p on triangle abc, as barycentric coordinates.
Vec3 closestBary(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return {1 - t, t, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return {1 - t, 0, t};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}
}  // namespace

SurfacePoint closestSurfacePoint(const Mesh& mesh, const Vec3& x) {
  if (mesh.numFaces() == 0) throw InvalidInputError("closest surface point: empty mesh");
  if (!x.allFinite()) throw InvalidInputError("closest surface point: non-finite position");
  SurfacePoint best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.face(f);
    const Vec3 b = closestBary(x, mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]));
    const Vec3 q =
        b[0] * mesh.position(t[0]) + b[1] * mesh.position(t[1]) + b[2] * mesh.position(t[2]);
    const double d = (q - x).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = SurfacePoint{f, b};
    }
  }
  return best;
}

Vec2 projectToFace(const Mesh& mesh, int f, const Vec3& v) {
  return mesh.faceFrame(f).toLocal(v);
}

}  // namespace vfd
