// vfd design DESIGN.json [--report R.json] [--field F.exr|F.ply] [--picture P.png [--show-regions]]
#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "design_run.hpp"

namespace vfd::cli {
namespace {

struct DesignArgs {
  fs::path design;
  DesignOutputs outputs;
  std::string view;  // --view "az,el[,dist]", degrees and mesh units
};

Action setupDesign(CLI::App& sub, const CommonOptions& common) {
  auto args = std::make_shared<DesignArgs>();
  sub.add_option("DESIGN", args->design, "Design document (JSON, see README.md)")->required();
  sub.add_option("--report", args->outputs.report, "Write the analysis report (JSON)");
  sub.add_option("--field", args->outputs.field,
                 "Write the field: F.exr samples it at every pixel of a plane/image domain "
                 "(2 float channels vx, vy; y down), F.ply is the domain mesh with per-vertex "
                 "vectors vx vy vz");
  sub.add_option("--picture", args->outputs.picture,
                 "Draw the field (flow texture, singularities, separatrices) on a plane/image "
                 "domain: .png, .jpg, .tif or .exr");
  const std::map<std::string, PictureOptions::Coloring> colorings = {
      {"grey", PictureOptions::Coloring::Grey},
      {"magnitude", PictureOptions::Coloring::Magnitude},
      {"curl", PictureOptions::Coloring::Curl}};
  sub.add_option("--coloring", args->outputs.picture_options.coloring,
                 "Picture colouring: grey, magnitude or curl")
      ->transform(CLI::CheckedTransformer(colorings, CLI::ignore_case))
      ->default_str("grey");
  sub.add_flag("--show-regions", args->outputs.show_regions,
               "Outline on the picture the region each applied edit changed (one colour per "
               "edit: orange, pink, violet, lime, white, brown, then again)");
  sub.add_option("--view", args->view, kViewHelp);
  sub.footer(
      "Validates the design document, builds its domain and field, applies its edits and\n"
      "analyses the result. Without outputs it prints a one-line summary.");
  return [args, &common] {
    const Design design = loadDesignInput(args->design);
    checkOutputKinds(design, args->outputs);
    if (!args->view.empty()) args->outputs.mesh_picture.camera = parseView(args->view);
    checkOutputs({args->outputs.report, args->outputs.field, args->outputs.picture},
                 {args->design, design.resolvedPath()});
    args->outputs.picture_options.seed = static_cast<std::uint32_t>(common.seed);
    args->outputs.mesh_picture.seed = static_cast<std::uint32_t>(common.seed);
    ProgressBar bar(common.quiet);
    const DesignRun run = runDesign(design, args->design, {common.threads, bar.callback()});
    writeDesignOutputs(run, args->outputs);
    bar.finish();
    if (!common.quiet)
      for (const auto& w : run.warnings) std::cerr << "warning: " << w << "\n";
    if (!common.quiet) std::cout << args->design.string() << ": " << summaryLine(run) << "\n";
  };
}

[[maybe_unused]] const bool design_registered = registerCommand(
    {"design", "Build, edit and analyse a designed field; write its report", 10, setupDesign});

}  // namespace
}  // namespace vfd::cli
