// The texture-synthesis step of `vfd demo`: a generated stripe exemplar and
// the bundled grass synthesised along a plane design with a center (paper
// §7.3, planar mode), side by side.
#include <algorithm>
#include <sstream>

#include "demo.hpp"
#include "design_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"

namespace vfd::cli {

namespace {

std::vector<GalleryItem> texsynthStep(const DemoContext& ctx) {
  const fs::path grassFile = ctx.samples_root / "images" / "samples" / "grass_gray.png";
  requireInputFile(grassFile);
  const int n = 256;
  Design design;
  design.domain.kind = Domain::Kind::Plane;
  design.domain.size = Vec2(n, n);
  Element center;
  center.type = ElementType::CcwCenter;
  center.at = Vec3(n / 2.0, n / 2.0, 0);
  design.elements.push_back(center);
  const fs::path designFile = ctx.out_dir / "texsynth_center_design.json";
  saveDesign(design, designFile);

  DesignRunOptions ro;
  ro.threads = ctx.common->threads;
  ro.analyze = false;
  const DesignRun run = runDesign(loadDesignInput(designFile), designFile, ro);
  SampleGridOptions so;
  so.threads = ctx.common->threads;
  const FieldGrid field = sampleFieldGrid(run.designed.field, n, n, so);

  texsynth::PlanarSynthesisOptions o;
  o.seed = ctx.common->seed;
  o.threads = ctx.common->threads;
  const texsynth::PlanarSynthesis stripes =
      texsynth::synthesizePlanar(texsynth::stripeExemplar({64, 64, 16, 0.5}), field, o);
  report(ctx.progress, 0.5, "texture synthesis");
  // The grass, cropped to 128 x 128 (the benchmark's exemplar size).
  const Image grassFull = readImage(grassFile);
  Image grass(128, 128, grassFull.channels, grassFull.encoding);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      for (int k = 0; k < grass.channels; ++k) grass.at(x, y, k) = grassFull.at(x + 64, y + 64, k);
  const texsynth::PlanarSynthesis grassRun = texsynth::synthesizePlanar(grass, field, o);

  // Side by side, a white gutter between (both grey).
  const int gutter = 8;
  Image both(2 * n + gutter, n, 1);
  std::fill(both.pixels.begin(), both.pixels.end(), 1.0f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      both.at(x, y, 0) = stripes.image.at(x, y, 0);
      both.at(n + gutter + x, y, 0) = grassRun.image.at(x, y, 0);
    }
  const fs::path out = ctx.out_dir / "texsynth_center.png";
  writeImage(out, both);
  report(ctx.progress, 1.0, "texture synthesis");

  std::ostringstream d;
  d << "vfd texsynth, planar mode: a " << n << " x " << n
    << " plane with one counter-clockwise center. Left: a generated 64 x 64 stripe exemplar "
    << "(mean neighbourhood error " << stripes.mean_error
    << "); the stripes close into rings. Right: a 128 x 128 crop of the bundled grass (error "
    << grassRun.mean_error << ").";
  return {{"Texture synthesis along a designed field",
           d.str(),
           {out.filename().string(), designFile.filename().string()}}};
}

[[maybe_unused]] const bool texsynth_registered = registerDemoStep({"texsynth", 30, texsynthStep});

}  // namespace
}  // namespace vfd::cli
