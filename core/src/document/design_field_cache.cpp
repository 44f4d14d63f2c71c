#include "vfd/core/document/design_field_cache.hpp"

#include <algorithm>
#include <utility>

namespace vfd {

namespace {

// The options that change a polar map (threads only set the workers).
bool sameResults(const PolarMapOptions& a, const PolarMapOptions& b) {
  const FastMarchingOptions &fa = a.fast_marching, &fb = b.fast_marching;
  return a.method == b.method && a.disk_share == b.disk_share &&
         a.trace_to_disk == b.trace_to_disk && a.max_trace_steps == b.max_trace_steps &&
         a.seed == b.seed && a.heat_time_factor == b.heat_time_factor &&
         fa.wavefront == fb.wavefront && fa.unfold_obtuse == fb.unfold_obtuse &&
         fa.seed_one_ring == fb.seed_one_ring && fa.max_unfold_steps == fb.max_unfold_steps &&
         fa.max_distance == fb.max_distance;
}

bool sameResults(const SmoothestOptions& a, const SmoothestOptions& b) {
  return a.support_rings == b.support_rings && a.connection.min_weight == b.connection.min_weight;
}

bool samePoint(const SurfacePoint& a, const SurfacePoint& b) {
  return a.face == b.face && a.bary == b.bary;
}

}  // namespace

DesignFieldCache::DesignFieldCache() = default;
DesignFieldCache::~DesignFieldCache() = default;

std::vector<const PolarMap*> DesignFieldCache::polarMaps(const std::shared_ptr<const Mesh>& mesh,
                                                         const PolarMapOptions& options,
                                                         const std::vector<SurfacePoint>& points) {
  if (!mapper_ || mapper_mesh_ != mesh || !sameResults(*mapper_options_, options)) {
    mapper_ = std::make_unique<PolarMapper>(mesh, options);
    mapper_mesh_ = mesh;
    mapper_options_ = options;
    maps_.clear();
  }
  std::vector<Map> kept;
  std::vector<const PolarMap*> out;
  for (const SurfacePoint& p : points) {
    auto in = [&](std::vector<Map>& list) {
      return std::find_if(list.begin(), list.end(),
                          [&](const Map& m) { return samePoint(m.point, p); });
    };
    if (auto k = in(kept); k != kept.end()) {  // a second element at the same point
      out.push_back(k->map.get());
      ++maps_reused_;
      continue;
    }
    if (auto old = in(maps_); old != maps_.end()) {
      kept.push_back(std::move(*old));
      maps_.erase(old);
      ++maps_reused_;
    } else {
      kept.push_back(Map{p, std::make_unique<PolarMap>(mapper_->compute(p))});
      ++maps_computed_;
    }
    out.push_back(kept.back().map.get());
  }
  maps_ = std::move(kept);
  return out;
}

const SmoothestDesigner& DesignFieldCache::smoothestDesigner(
    const std::shared_ptr<const Mesh>& mesh, const SmoothestOptions& options) {
  if (!designer_ || designer_mesh_ != mesh || !sameResults(*designer_options_, options)) {
    designer_.reset();  // one factorisation in memory at a time
    designer_ = std::make_unique<SmoothestDesigner>(mesh, options);
    designer_mesh_ = mesh;
    designer_options_ = options;
  }
  return *designer_;
}

}  // namespace vfd
