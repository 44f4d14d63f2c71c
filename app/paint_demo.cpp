// The painterly step of `vfd demo`: the bundled cat photo painted with a
// designed field (centers of opposite orientation in the eyes, a saddle under
// the nose, regular elements along the ears, cheeks and chin, as in the
// paper's Fig. 20) and with Hertzmann's gradient directions, side by side.
#include <algorithm>
#include <sstream>

#include "demo.hpp"
#include "paint_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd::cli {

namespace {

long long strokeCount(const PaintSummary& s) {
  long long n = 0;
  for (const auto& l : s.layers) n += l.strokes;
  return n;
}

std::vector<GalleryItem> paintStep(const DemoContext& ctx) {
  const fs::path photo = ctx.samples_root / "images" / "samples" / "cat_chelsea.png";
  const fs::path designFile = ctx.samples_root / "painterly" / "designs" / "cat_chelsea.json";
  requireInputFile(photo);
  requireInputFile(designFile);
  // A copy of the design next to the results (saveDesign rewrites its path).
  const fs::path design = ctx.out_dir / "cat_design.json";
  saveDesign(loadDesign(designFile), design);

  PaintRequest field;
  field.photo = photo;
  field.design = design;
  field.output = ctx.out_dir / "cat_field.png";
  field.report =
      ctx.out_dir / "cat_field_paint.json";  // a paint run's figures, not a design report
  field.style = painterly::preset("impressionist");
  field.seed = ctx.common->seed;
  field.threads = ctx.common->threads;
  field.quiet = true;
  const PaintSummary fieldRun = runPaint(field);
  report(ctx.progress, 0.5, "painting");

  PaintRequest gradient = field;
  gradient.design.clear();
  gradient.direction = painterly::Direction::Gradient;
  gradient.output = ctx.out_dir / "cat_gradient.png";
  gradient.report.clear();
  const PaintSummary gradientRun = runPaint(gradient);

  const fs::path both = ctx.out_dir / "cat_field_vs_gradient.png";
  writeImage(both, sideBySide(readImage(field.output), readImage(gradient.output), 8));
  report(ctx.progress, 1.0, "painting");

  std::ostringstream d;
  d << "Hertzmann's impressionist style on the bundled cat photo (" << fieldRun.width << " x "
    << fieldRun.height << "). Left: strokes along a designed field (two centers of opposite "
    << "orientation in the eyes, a saddle under the nose, six regular elements along the ears, "
    << "cheeks and chin, as in the paper's Fig. 20), " << strokeCount(fieldRun)
    << " strokes. Right: Hertzmann's own directions, across the photo's luminance gradient, "
    << strokeCount(gradientRun) << " strokes.";
  return {{"Painterly rendering with a designed field",
           d.str(),
           {both.filename().string(), design.filename().string(), field.output.filename().string(),
            gradient.output.filename().string(), field.report.filename().string()}}};
}

[[maybe_unused]] const bool paint_registered = registerDemoStep({"paint", 20, paintStep});

}  // namespace
}  // namespace vfd::cli
