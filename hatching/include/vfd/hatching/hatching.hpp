#pragma once
// Pencil hatching of a mesh along a designed field (paper §7.2, Fig. 21): the
// mesh rendered into a G-buffer with the field projected per pixel, an IBFV
// texture advected along that field on the visible surface (ibfv.hpp), its
// values equalised and thresholded by the tone from lighting (tone.hpp) so
// that stroke density follows tone, the perpendicular field hatched over the
// darkest tones when asked (cross-hatching), silhouette and crease lines
// (feature_lines.hpp), graphite broken by the paper's grain (paper_grain.hpp).
// Pixels off the surface are exactly the paper colour. Deterministic: the
// same inputs and seed give the same bytes for any thread count.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/hatching/hatch_style.hpp"
#include "vfd/hatching/ibfv.hpp"
#include "vfd/images/image.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct HatchOptions {
  /// Picture size in pixels.
  int width = 1024;
  int height = 1024;
  /// View (rasterizer.hpp); the default looks down -z with +y up.
  CameraOptions camera{.azimuth = 0.0, .elevation = 0.0};
  /// Advection steps of the still, each way (64 steps: streaks converge when
  /// (1 - alpha)^steps is small).
  int steps = 64;
  HatchStyle style = hatchStyle(HatchPreset::Pencil);
  /// Hatch the perpendicular field too, over the darkest tones.
  bool cross = false;
  std::uint32_t seed = 1;
  /// Worker threads (0 = all cores); the picture does not depend on it.
  int threads = 0;
  ProgressFn progress;
  /// Polled at every progress report, after rasterising, at the end of the
  /// preparation and after every IBFV step (ibfv.hpp): once set, the
  /// constructor, still() and frames() throw CancelledError within the
  /// preparation's maps, tone, lines and grain or one advection step. Null: never.
  const CancelFlag* cancel = nullptr;
};

/// A prepared hatching: G-buffer, advection maps, tone, lines and grain for
/// one field, view and style; pictures are made from it.
class Hatcher {
 public:
  /// Throws InvalidInputError for a non-positive size, negative steps, a bad
  /// camera or a field on a mesh without faces.
  Hatcher(const VectorField& field, const HatchOptions& options);
  ~Hatcher();
  Hatcher(const Hatcher&) = delete;
  Hatcher& operator=(const Hatcher&) = delete;

  /// The still: forward and backward advection averaged (symmetric streaks).
  Image still();
  /// An animated flow sequence: after `options.steps` warm-up steps along the
  /// field, calls frame(i, picture) for i = 0..count-1, one step apart.
  void frames(int count, const std::function<void(int, const Image&)>& frame);

  const GBuffer& gbuffer() const;
  const Camera& camera() const;
  /// The IBFV texture of the last still along the field ([0, 1], 0 off the surface).
  const std::vector<float>& texture() const;
  /// Per pixel 1 - N.L (0 off the surface).
  const std::vector<float>& unlit() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// Hatcher(field, options).still().
Image hatch(const VectorField& field, const HatchOptions& options = {});

}  // namespace vfd
