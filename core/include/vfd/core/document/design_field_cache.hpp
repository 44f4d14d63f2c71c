#pragma once
// What building a design's field keeps for the next build on the same mesh:
// the interactive loop of the studio rebuilds the field on every drag, and
// most of that work does not depend on the element that moved.
//
//   paper method, mesh domains: the PolarMapper (the fast-marching setup,
//     or the vector heat factorisation) and the polar map about every
//     element point of the last build; a build computes maps only for points
//     it has not seen (a dragged element), a turned or rescaled element
//     reuses its map;
//   smoothest method: the SmoothestDesigner (the cotan Laplacian's
//     factorisation) of the mesh.
//
// A build with a cache gives exactly the field of a build without one (the
// same maps and factors, the same sums in the same order): buildDesignField
// and the builders take it through DesignFieldOptions::cache. Entries are
// keyed by the mesh (its identity: the studio reuses one mesh object across
// drags) and the options that change results; a different mesh or options
// replace them. Not thread-safe: one build at a time per cache.
#include <memory>
#include <optional>
#include <vector>

#include "vfd/core/field/smoothest_field.hpp"
#include "vfd/core/geodesics/polar_map.hpp"

namespace vfd {

class DesignFieldCache {
 public:
  DesignFieldCache();
  ~DesignFieldCache();
  DesignFieldCache(const DesignFieldCache&) = delete;
  DesignFieldCache& operator=(const DesignFieldCache&) = delete;

  /// The polar maps about the given points on mesh, computed with options
  /// (threads only sets the workers): maps of points of the previous call
  /// are reused, the others computed; maps no longer asked for are dropped.
  /// The pointers stay valid until the next call. Throws as PolarMapper.
  std::vector<const PolarMap*> polarMaps(const std::shared_ptr<const Mesh>& mesh,
                                         const PolarMapOptions& options,
                                         const std::vector<SurfacePoint>& points);

  /// The smoothest designer of mesh with options (made on first use, kept
  /// while the mesh and the options are the same). Throws as
  /// SmoothestDesigner.
  const SmoothestDesigner& smoothestDesigner(const std::shared_ptr<const Mesh>& mesh,
                                             const SmoothestOptions& options);

  /// Polar maps computed and reused since the cache was made (for tests and
  /// benchmarks).
  int mapsComputed() const { return maps_computed_; }
  int mapsReused() const { return maps_reused_; }

 private:
  struct Map {
    SurfacePoint point;
    std::unique_ptr<PolarMap> map;
  };
  std::shared_ptr<const Mesh> mapper_mesh_;
  std::optional<PolarMapOptions> mapper_options_;
  std::unique_ptr<PolarMapper> mapper_;
  std::vector<Map> maps_;
  std::shared_ptr<const Mesh> designer_mesh_;
  std::optional<SmoothestOptions> designer_options_;
  std::unique_ptr<SmoothestDesigner> designer_;
  int maps_computed_ = 0, maps_reused_ = 0;
};

}  // namespace vfd
