// vfd design DESIGN.json [--report R.json] [--picture P.png]
#include <iostream>

#include "cli_common.hpp"
#include "design_run.hpp"

namespace vfd::cli {
namespace {

struct DesignArgs {
  fs::path design;
  DesignOutputs outputs;
};

Action setupDesign(CLI::App& sub, const CommonOptions& common) {
  auto args = std::make_shared<DesignArgs>();
  sub.add_option("DESIGN", args->design, "Design document (JSON, see README.md)")->required();
  sub.add_option("--report", args->outputs.report, "Write the analysis report (JSON)");
  sub.footer(
      "Validates the design document, builds its domain and field, applies its edits and\n"
      "analyses the result. Without outputs it prints a one-line summary.");
  return [args, &common] {
    const Design design = loadDesignInput(args->design);
    checkOutputs({args->outputs.report, args->outputs.picture},
                 {args->design, design.resolvedPath()});
    ProgressBar bar(common.quiet);
    const DesignRun run = runDesign(design, args->design, {common.threads, bar.callback()});
    writeDesignOutputs(run, args->outputs);
    bar.finish();
    if (!common.quiet) std::cout << args->design.string() << ": " << summaryLine(run) << "\n";
  };
}

[[maybe_unused]] const bool registered =
    registerCommand({"design", "Build, edit and analyse a designed field; write its report", 10,
                     setupDesign});

}  // namespace
}  // namespace vfd::cli
