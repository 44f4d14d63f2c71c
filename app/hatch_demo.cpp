// The hatching step of `vfd demo`: the bundled bunny hatched in pencil along a
// designed field and along the same field turned by pi/3 (a rotate edit of
// the whole surface), side by side as in the paper's Fig. 21, and the cow in
// ink.
#include <numbers>
#include <sstream>

#include "demo.hpp"
#include "hatch_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd::cli {

namespace {

Element element(ElementType type, const Vec3& at, const Vec3& vector = Vec3::Zero()) {
  Element e;
  e.type = type;
  e.at = at;
  e.vector = vector;
  return e;
}

Design meshDesign(const fs::path& mesh, double decay, std::vector<Element> elements) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = fs::absolute(mesh).string();
  d.decay = decay;
  d.elements = std::move(elements);
  return d;
}

HatchRequest request(const DemoContext& ctx, const fs::path& design, const fs::path& out,
                     HatchPreset preset) {
  HatchRequest r;
  r.design = design;
  r.output = out;
  r.preset = preset;
  r.options.width = 640;
  r.options.height = 640;
  r.options.style = hatchStyle(preset);
  r.seed = ctx.common->seed;
  r.threads = ctx.common->threads;
  r.quiet = true;
  return r;
}

std::vector<GalleryItem> hatchStep(const DemoContext& ctx) {
  const fs::path bunny = ctx.samples_root / "meshes" / "bunny_small.obj";
  const fs::path cow = ctx.samples_root / "meshes" / "cow.obj";
  requireInputFile(bunny);
  requireInputFile(cow);
  // The bunny: a source on the cheek and a saddle on the back.
  Design field = meshDesign(bunny, 0.01,
                            {element(ElementType::Source, {-1.5, 5, 1.5}),
                             element(ElementType::Saddle, {2.0, 4.0, 2.0})});
  const fs::path field_doc = ctx.out_dir / "hatch_bunny_design.json";
  saveDesign(field, field_doc);
  Design turned = field;
  Edit rotate;
  rotate.op = Edit::Op::Rotate;
  rotate.angle = std::numbers::pi / 3;
  turned.edits = {rotate};
  const fs::path turned_doc = ctx.out_dir / "hatch_bunny_rotated_design.json";
  saveDesign(turned, turned_doc);
  const fs::path a = ctx.out_dir / "hatch_bunny.png", b = ctx.out_dir / "hatch_bunny_rotated.png";
  const HatchSummary sa = runHatch(request(ctx, field_doc, a, HatchPreset::Pencil));
  report(ctx.progress, 0.35, "hatching");
  const HatchSummary sb = runHatch(request(ctx, turned_doc, b, HatchPreset::Pencil));
  report(ctx.progress, 0.7, "hatching");
  const fs::path both = ctx.out_dir / "hatch_bunny_side_by_side.png";
  writeImage(both, sideBySide(readImage(a), readImage(b), 8));
  // The cow in ink: strokes running down the flanks from two regular elements.
  const Design cow_design =
      meshDesign(cow, 0.3,
                 {element(ElementType::Regular, {0.0, 0.1, 0.16}, {0.3, -1.0, 0.0}),
                  element(ElementType::Regular, {0.0, 0.1, -0.16}, {0.3, -1.0, 0.0})});
  const fs::path cow_doc = ctx.out_dir / "hatch_cow_design.json";
  saveDesign(cow_design, cow_doc);
  const fs::path c = ctx.out_dir / "hatch_cow_ink.png";
  HatchRequest cow_request = request(ctx, cow_doc, c, HatchPreset::Ink);
  cow_request.options.width = 800;
  cow_request.options.height = 560;
  cow_request.options.cross = true;
  const HatchSummary sc = runHatch(cow_request);
  report(ctx.progress, 1.0, "hatching");
  std::ostringstream d;
  d << "Pencil hatching by image based flow visualisation on the surface (vfd hatch, van Wijk "
       "2002/2003, paper §7.2): left along a designed field (a source on the cheek, a saddle on "
       "the back), right along the same field turned by pi/3 in every tangent plane (a rotate "
       "edit), as in the paper's Fig. 21. Tone follows a key light from the upper left; "
       "silhouettes and creases are drawn. "
    << sa.line << "; " << sb.line << ".";
  std::ostringstream e;
  e << "The cow in ink, cross-hatched in the darkest tones (--preset ink --cross): " << sc.line
    << ".";
  return {{"Hatching along a designed field",
           d.str(),
           {both.filename().string(), a.filename().string(), b.filename().string(),
            field_doc.filename().string(), turned_doc.filename().string()}},
          {"Ink", e.str(), {c.filename().string(), cow_doc.filename().string()}}};
}

[[maybe_unused]] const bool hatch_registered = registerDemoStep({"hatch", 30, hatchStep});

}  // namespace
}  // namespace vfd::cli
