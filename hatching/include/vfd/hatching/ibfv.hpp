#pragma once
// Image based flow visualisation in image space (van Wijk 2002; on surfaces,
// IBFVS, van Wijk 2003): a texture F on the visible surface is advected along
// the surface field projected into the image, and each step blends in a
// time-periodic noise,
//   F_{t+1}(x) = (1 - alpha) F_t(x - d(x)) + alpha N(x, t),
// with d(x) the projected field's direction scaled to `step` pixels. The
// noise is a grid of cells of `noise_cell` pixels, each with a random phase;
// a cell's value is a square wave in time, 1 while (t / patterns + phase)
// mod 1 >= 1/2 (the sample's 32 patterns). The previous frame is sampled
// bilinearly, only from neighbours on the same surface (covered, depth within
// `depth_tolerance`): nothing smears across silhouettes or in from the
// background, and a pixel whose source is hidden or off the surface
// (disocclusion) is re-seeded: it reads only itself, so from there on it holds
// the blend of its own noise, and streaks start there as LIC kernels do at a
// boundary. Noise is injected on the surface
// only; F stays 0 elsewhere. F is float, so there is no 8-bit banding.
//
// The camera and field do not move during a still, so the backward map of
// each pixel is computed once (AdvectionMap) and a step is a gather of four
// weighted neighbours per covered pixel; the result does not depend on the
// thread count.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/types.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct IbfvOptions {
  /// Blend factor of the injected noise per step (van Wijk's sample: 0.12).
  double alpha = 0.12;
  /// Advection per step in pixels along the projected field's direction.
  double step = 2.0;
  /// Size of one noise cell in pixels (the sample's texel covers ~4 px).
  double noise_cell = 4.0;
  /// Length of the noise's time period in steps (the sample's 32 patterns).
  int patterns = 32;
  /// Two neighbours are on the same surface when their depths differ by
  /// less than this share of the pixel's depth.
  double depth_tolerance = 0.02;
  /// Projected field lengths below this share of the median length advect
  /// proportionally less (a singularity shows no streaks, as in IBFV).
  double slow_share = 0.05;
  /// Seed of the noise phases.
  std::uint32_t seed = 1;
  /// Worker threads (0 = all cores); results do not depend on it.
  int threads = 0;
  /// Polled after every advection step (all workers take the same decision at
  /// the step's barrier): once set, advance() and ibfvStill() throw
  /// CancelledError within one step of each direction. Null: never.
  const CancelFlag* cancel = nullptr;
};

/// The backward map of one advection direction. Covered pixels are stored as
/// runs along rows; for each covered pixel (in run order) the offset from the
/// pixel to the top-left corner of its source point's bilinear quad and the
/// four corner weights (top-left, top-right, bottom-left, bottom-right) in
/// 1/255, summing to 255; a re-seeded pixel (no corner on its surface) has
/// offset (0, 0) and weights (255, 0, 0, 0): it reads itself.
struct AdvectionMap {
  struct Run {
    std::int32_t y = 0, x0 = 0, x1 = 0;  // pixels x0 <= x < x1 of row y
    std::int32_t first = 0;              // index of pixel x0 in `entries`
  };
  struct Entry {
    std::int8_t dx = 0, dy = 0;
    std::array<std::uint8_t, 4> w{};
  };
  int width = 0, height = 0;
  std::vector<Run> runs;
  std::vector<Entry> entries;
  /// Number of covered pixels.
  std::size_t size() const { return entries.size(); }
};

/// Backward map along `direction` (+1: the texture moves along the field,
/// -1: against it) from a G-buffer with its field (GBuffer::field). Throws
/// InvalidInputError when the G-buffer has no field or options are out of
/// range (alpha in (0, 1], 0 <= step <= 64, noise_cell > 0, patterns >= 2).
AdvectionMap advectionMap(const GBuffer& g, double direction, const IbfvOptions& options = {});

/// An IBFV texture being advected: run steps, read the texture.
class IbfvTexture {
 public:
  /// Starts from the noise at time 0 on the map's covered pixels.
  IbfvTexture(const AdvectionMap& map, const IbfvOptions& options);
  /// Runs `steps` advection steps (parallel over pixels, the same result for
  /// any thread count). Throws CancelledError when the options' cancel flag is
  /// seen set after a step; the texture is then unspecified.
  void advance(int steps);
  /// Steps run so far.
  int time() const { return time_; }
  /// The texture, width x height row-major, values in [0, 1], 0 off the surface.
  std::vector<float> texture() const;
  /// The texture with its zero border, (width + 2) x (height + 2) row-major.
  const std::vector<float>& values() const { return a_; }

 private:
  const AdvectionMap* map_;
  IbfvOptions options_;
  std::vector<std::uint8_t> phase_;  // per covered pixel, in run order
  std::vector<float> a_, b_;         // (width + 2) x (height + 2), a 0 border
  int time_ = 0;
};

/// The still IBFV texture of a G-buffer: `steps` steps along the field and
/// `steps` against it, averaged so that streaks are symmetric about each
/// pixel (van Wijk 2003). Values in [0, 1], 0 off the surface.
std::vector<float> ibfvStill(const GBuffer& g, int steps, const IbfvOptions& options = {});

/// The same from maps already made (advectionMap with +1 and -1). `progress`
/// (when set) is called on the calling thread with the share of steps done,
/// every kIbfvProgressSteps steps of both directions.
std::vector<float> ibfvStill(const AdvectionMap& forward, const AdvectionMap& backward, int steps,
                             const IbfvOptions& options,
                             const std::function<void(double)>& progress = {});

inline constexpr int kIbfvProgressSteps = 8;

}  // namespace vfd
