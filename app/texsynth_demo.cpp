// The texture-synthesis steps of `vfd demo`: a generated stripe exemplar and
// the bundled grass synthesised along a plane design with a center (paper
// §7.3, planar mode), side by side; stripes on the bunny with the paper's
// Fig. 2 design (a source on the forehead, a sink at the tail) beside the same
// design after the tail's sink has been moved under the chest.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "demo.hpp"
#include "design_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/vertex_color_picture.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"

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

/// The paper's Fig. 2 design on the bundled bunny; with `moved`, the tail's
/// sink moved under the chest by the design's own move edit (paper §5.3).
Design bunnyStripeDesign(const fs::path& mesh, bool moved) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = mesh.string();
  Element source, sink;
  source.type = ElementType::Source;
  source.at = Vec3(-3.2, 7.0, 1.0);
  sink.type = ElementType::Sink;
  sink.at = Vec3(4.6, 3.0, -0.5);
  d.elements = {source, sink};
  if (moved) {
    Edit e;
    e.op = Edit::Op::Move;
    e.singularities = {sink.at};
    e.to = Vec3(-1.0, 0.2, 1.5);
    d.edits.push_back(e);
  }
  return d;
}

std::vector<GalleryItem> texsynthBunnyStep(const DemoContext& ctx) {
  const fs::path mesh = ctx.samples_root / "meshes" / "bunny_small.obj";
  if (!fs::exists(mesh)) return {};
  const Image stripes = texsynth::stripeExemplar({128, 128, 16, 0.5});
  std::vector<Image> pictures;
  std::vector<std::string> files;
  std::ostringstream d;
  d << "vfd texsynth on a mesh: a generated 128 x 128 stripe exemplar on the bunny. Left: the "
       "paper's Fig. 2 design, a source on the forehead and a sink at the tail, where the "
       "stripes run together and break up. Right: the same design after the sink has been "
       "moved under the chest (a move edit): the stripes bend around the tail.";
  for (bool moved : {false, true}) {
    const fs::path file =
        ctx.out_dir / (moved ? "texsynth_bunny_moved_design.json" : "texsynth_bunny_design.json");
    saveDesign(bunnyStripeDesign(mesh, moved), file);
    DesignRunOptions ro;
    ro.threads = ctx.common->threads;
    ro.analyze = false;
    const DesignRun run = runDesign(loadDesignInput(file), file, ro);
    texsynth::SurfaceSynthesisOptions o;
    o.seed = ctx.common->seed;
    o.threads = ctx.common->threads;
    o.progress = [&](double f, const std::string& what) {
      report(ctx.progress, (moved ? 0.5 : 0.0) + 0.45 * f, what);
    };
    const texsynth::SurfaceSynthesis r =
        texsynth::synthesizeSurface(stripes, run.designed.field, o);
    std::vector<Vec3> colours(r.coords.size());
    for (size_t v = 0; v < colours.size(); ++v) colours[v] = Vec3::Constant(r.colors[v]);
    VertexColorPictureOptions po;
    po.width = po.height = 360;
    po.camera.azimuth = 75 * std::acos(-1.0) / 180;  // from behind the right flank: the tail
    po.camera.elevation = 10 * std::acos(-1.0) / 180;
    po.threads = ctx.common->threads;
    pictures.push_back(vertexColorPicture(*r.mesh, colours, po));
    files.push_back(file.filename().string());
    d << (moved ? " Moved: " : " Fig. 2: ") << r.coords.size()
      << " points, mean neighbourhood error " << r.mean_error << ".";
  }
  const fs::path out = ctx.out_dir / "texsynth_bunny.jpg";
  writeImage(out, sideBySide(pictures[0], pictures[1], 8));
  report(ctx.progress, 1.0, "texture synthesis on the bunny");
  files.insert(files.begin(), out.filename().string());
  return {{"Stripes on the bunny: a sink at the tail, then moved", d.str(), files}};
}

[[maybe_unused]] const bool texsynth_registered = registerDemoStep({"texsynth", 30, texsynthStep});
[[maybe_unused]] const bool texsynth_bunny_registered =
    registerDemoStep({"texsynth_bunny", 31, texsynthBunnyStep});

}  // namespace
}  // namespace vfd::cli
