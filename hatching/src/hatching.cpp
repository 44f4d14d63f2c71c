#include "vfd/hatching/hatching.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/hatching/feature_lines.hpp"
#include "vfd/hatching/paper_grain.hpp"
#include "vfd/render/display_field.hpp"

namespace vfd {

namespace {

constexpr int kBins = 4096;

/// Maps texture values on covered pixels to their rank in [0, 1] (histogram
/// equalisation with kBins bins; integer counts, so independent of threads).
std::vector<float> equalize(const std::vector<float>& tex, const GBuffer& g) {
  std::vector<std::int64_t> hist(kBins + 1, 0);
  std::int64_t covered = 0;
  auto bin = [](float v) { return std::clamp(static_cast<int>(v * kBins), 0, kBins - 1); };
  for (size_t k = 0; k < tex.size(); ++k)
    if (g.face[k] >= 0) {
      ++hist[bin(tex[k])];
      ++covered;
    }
  std::vector<float> rank(kBins);
  std::int64_t below = 0;
  for (int b = 0; b < kBins; ++b) {
    rank[b] = covered ? static_cast<float>((below + 0.5 * hist[b]) / covered) : 0.5f;
    below += hist[b];
  }
  std::vector<float> out(tex.size(), 0.0f);
  for (size_t k = 0; k < tex.size(); ++k)
    if (g.face[k] >= 0) out[k] = rank[bin(tex[k])];
  return out;
}

float clamp01(double v) {
  return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

}  // namespace

struct Hatcher::State {
  HatchOptions options;
  HatchStyle style;
  Camera camera;
  GBuffer g;
  IbfvOptions ibfv;
  AdvectionMap forward, backward, cross_forward, cross_backward;
  std::vector<float> unlit, tone, lines, grain, texture;
  std::vector<Vec2> cross_field;
  double progress_at = 0.0;  // still(): where the next advection's progress starts

  /// Reports progress after polling the cancel flag: every stage boundary is
  /// a cancellation point.
  void report(double f, const std::string& what) const {
    throwIfCancelled(options.cancel, "hatch");
    if (options.progress) options.progress(f, what);
  }

  /// The picture from the main texture and, with cross-hatching, the
  /// perpendicular one (both equalised).
  Image compose(const std::vector<float>& main, const std::vector<float>* perpendicular) const {
    const int W = g.width, H = g.height;
    Image img(W, H, 3);
    const Rgb paper = style.paper, medium = style.medium;
    const double soft = std::max(style.softness, 1e-3);
    const std::vector<float> h1 = equalize(main, g);
    const std::vector<float> h2 =
        perpendicular ? equalize(*perpendicular, g) : std::vector<float>();
    parallelChunks(
        static_cast<long long>(W) * H, options.threads, [&](long long b, long long e, int) {
          for (long long k = b; k < e; ++k) {
            float* px = &img.pixels[static_cast<size_t>(k) * 3];
            double d = 0;
            if (g.face[k] >= 0) {
              const double t = tone[k];
              d = clamp01((t - h1[k]) / soft + 0.5) * clamp01(t / 0.05);
              if (perpendicular) {
                const double t2 = (t - style.cross_start) / std::max(1e-6, 1.0 - style.cross_start);
                if (t2 > 0) {
                  const double d2 = clamp01((t2 - h2[k]) / soft + 0.5) * clamp01(t2 / 0.1);
                  d = 1 - (1 - d) * (1 - d2);
                }
              }
              d = std::max(d, style.smudge * t);
              const double deposit = clamp01(1.0 - style.grain + 2.0 * style.grain * grain[k]);
              d *= deposit;
              const double line = lines[k] * style.line_darkness * deposit;
              d = 1 - (1 - d) * (1 - line);
            }
            px[0] = static_cast<float>(paper.r + (medium.r - paper.r) * d);
            px[1] = static_cast<float>(paper.g + (medium.g - paper.g) * d);
            px[2] = static_cast<float>(paper.b + (medium.b - paper.b) * d);
            if (d == 0) {  // blank paper, bit-exact
              px[0] = paper.r;
              px[1] = paper.g;
              px[2] = paper.b;
            }
          }
        });
    return img;
  }
};

Hatcher::Hatcher(const VectorField& designed, const HatchOptions& o)
    : s_(std::make_unique<State>()) {
  if (o.width <= 0 || o.height <= 0)
    throw InvalidInputError("hatch: size " + std::to_string(o.width) + "x" +
                            std::to_string(o.height) + " must be positive");
  if (o.steps < 0)
    throw InvalidInputError("hatch: steps " + std::to_string(o.steps) + " must not be negative");
  if (designed.mesh().numFaces() == 0) throw InvalidInputError("hatch: the mesh has no faces");
  // Streaks follow the direction; only the field's zeros slow them
  // (render/display_field.hpp).
  const VectorField field = displayField(designed);
  State& s = *s_;
  s.options = o;
  s.style = o.style;
  s.report(0.0, "rasterising");
  s.camera = makeCamera(field.mesh(), o.width, o.height, o.camera);
  s.g = rasterize(field, s.camera, o.threads);
  s.ibfv.alpha = s.style.alpha;
  s.ibfv.step = s.style.step;
  s.ibfv.noise_cell = s.style.noise_cell;
  s.ibfv.patterns = s.style.patterns;
  s.ibfv.seed = o.seed;
  s.ibfv.threads = o.threads;
  s.ibfv.cancel = o.cancel;
  throwIfCancelled(o.cancel, "hatch");
  s.forward = advectionMap(s.g, 1.0, s.ibfv);
  s.backward = advectionMap(s.g, -1.0, s.ibfv);
  if (o.cross) {
    // The perpendicular field: each vertex's vector turned by pi/2 in its
    // tangent plane (a rotation commutes with the transport of Eq. 10).
    std::vector<Vec2> turned(field.values());
    for (Vec2& v : turned) v = Vec2(-v.y(), v.x());
    const VectorField perpendicular(field.meshPtr(), std::move(turned));
    GBuffer g2 = s.g;
    g2.field = projectField(perpendicular, s.camera, s.g, o.threads);
    IbfvOptions cross = s.ibfv;
    cross.seed = o.seed ^ 0x5bd1e995U;
    s.cross_forward = advectionMap(g2, 1.0, cross);
    s.cross_backward = advectionMap(g2, -1.0, cross);
  }
  s.unlit = unlitAmount(field.mesh(), s.camera, s.g, o.threads);
  s.tone.resize(s.unlit.size());
  parallelChunks(
      static_cast<long long>(s.unlit.size()), o.threads, [&](long long b, long long e, int) {
        for (long long k = b; k < e; ++k)
          s.tone[k] =
              s.g.face[k] >= 0 ? static_cast<float>(toneOf(s.unlit[k], s.style.tone)) : 0.0f;
      });
  FeatureLineOptions lines;
  lines.radius = s.style.line_radius;
  lines.threads = o.threads;
  s.lines = featureLines(s.g, lines);
  PaperGrainOptions grain;
  grain.scale = s.style.grain_scale;
  grain.seed = o.seed * 2654435761U + 7;
  grain.threads = o.threads;
  s.grain = paperGrain(s.g, grain);  // read on covered pixels only
  throwIfCancelled(o.cancel, "hatch");
}

Hatcher::~Hatcher() = default;

Image Hatcher::still() {
  State& s = *s_;
  auto both = [&](const AdvectionMap& fwd, const AdvectionMap& bwd, std::uint32_t seed, double to) {
    IbfvOptions ibfv = s.ibfv;
    ibfv.seed = seed;
    const double from = s.progress_at;
    std::vector<float> out = ibfvStill(fwd, bwd, s.options.steps, ibfv, [&](double f) {
      s.report(from + (to - from) * f, "advecting");
    });
    s.progress_at = to;
    s.report(to, "advecting");
    return out;
  };
  const double split = s.options.cross ? 0.55 : 0.95;
  s.progress_at = 0.0;
  s.texture = both(s.forward, s.backward, s.ibfv.seed, split);
  std::vector<float> perpendicular;
  if (s.options.cross)
    perpendicular = both(s.cross_forward, s.cross_backward, s.ibfv.seed ^ 0x5bd1e995U, 0.95);
  Image img = s.compose(s.texture, s.options.cross ? &perpendicular : nullptr);
  s.report(1.0, "done");
  return img;
}

void Hatcher::frames(int count, const std::function<void(int, const Image&)>& frame) {
  State& s = *s_;
  IbfvTexture f(s.forward, s.ibfv);
  std::unique_ptr<IbfvTexture> c;
  if (s.options.cross) {
    IbfvOptions cross = s.ibfv;
    cross.seed = s.ibfv.seed ^ 0x5bd1e995U;
    c = std::make_unique<IbfvTexture>(s.cross_forward, cross);
  }
  f.advance(s.options.steps);
  if (c) c->advance(s.options.steps);
  for (int i = 0; i < count; ++i) {
    if (i > 0) {
      f.advance(1);
      if (c) c->advance(1);
    }
    s.texture = f.texture();
    std::vector<float> perpendicular;
    if (c) perpendicular = c->texture();
    frame(i, s.compose(s.texture, c ? &perpendicular : nullptr));
    s.report(double(i + 1) / count, "frames");
  }
}

const GBuffer& Hatcher::gbuffer() const {
  return s_->g;
}
const Camera& Hatcher::camera() const {
  return s_->camera;
}
const std::vector<float>& Hatcher::texture() const {
  return s_->texture;
}
const std::vector<float>& Hatcher::unlit() const {
  return s_->unlit;
}

Image hatch(const VectorField& field, const HatchOptions& options) {
  return Hatcher(field, options).still();
}

}  // namespace vfd
