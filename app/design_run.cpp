#include "design_run.hpp"

#include <map>
#include <sstream>

#include "cli_common.hpp"
#include "vfd/core/analysis.hpp"
#include "vfd/core/design_io.hpp"
#include "vfd/core/errors.hpp"
#include "vfd/core/report_io.hpp"

namespace vfd::cli {

namespace fs = std::filesystem;

Design loadDesignInput(const fs::path& file) {
  requireInputFile(file);
  Design design = loadDesign(file);
  if (design.domain.kind != Domain::Kind::Plane) {
    const fs::path p = design.resolvedPath();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw IoError(inFile(file, "domain.path: " + std::string(fs::exists(p, ec) ? "not a file" : "no such file") +
                                     " \"" + p.string() + "\""));
  }
  return design;
}

namespace {

/// Progress of one stage mapped into [from, to] of the whole run.
ProgressFn stage(const ProgressFn& progress, double from, double to) {
  if (!progress) return {};
  return [progress, from, to](double f, const std::string& what) {
    progress(from + (to - from) * f, what);
  };
}

DesignedField buildField(const Design& design, const DesignRunOptions& options) {
  if (design.domain.kind == Domain::Kind::Image)
    throw Error("domain: image domains need the images module, which this build lacks");
  DesignFieldOptions field_options;
  field_options.threads = options.threads;
  return buildDesignField(design, field_options);
}

/// Edits recorded as not carried out (the field is left as it was).
std::vector<EditResult> unappliedEdits(const Design& design, const std::string& why) {
  std::vector<EditResult> results;
  for (const Edit& e : design.edits) {
    EditResult r;
    r.op = e.op;
    r.ok = false;
    r.message = why;
    results.push_back(r);
  }
  return results;
}

}  // namespace

DesignRun runDesign(const Design& design, const fs::path& file, const DesignRunOptions& options) {
  DesignRun run;
  run.design = design;
  run.file = file;
  const std::vector<fs::path> named = {design.resolvedPath()};
  withFile(file, named, [&] {
    report(options.progress, 0.0, "building the field");
    run.designed = buildField(design, options);
    run.report.edits = unappliedEdits(design, "not applied: this build has no editing module");
    run.report.domain = summarize(*run.designed.mesh);
    run.report.planar_document = design.domain.kind != Domain::Kind::Mesh;
    AnalysisOptions analysis;
    analysis.threads = options.threads;
    analysis.progress = stage(options.progress, 0.3, 1.0);
    run.report.topology = analyze(run.designed.field, analysis);
    report(options.progress, 1.0, "done");
  });
  return run;
}

void writeDesignOutputs(const DesignRun& run, const DesignOutputs& outputs) {
  if (!outputs.report.empty()) saveReport(run.report, outputs.report);
}

std::string singularityCounts(const Topology& topology) {
  std::map<std::string, int> counts;
  for (const auto& sing : topology.singularities) ++counts[toString(sing.type)];
  std::ostringstream s;
  s << topology.singularities.size()
    << (topology.singularities.size() == 1 ? " singularity" : " singularities");
  if (!counts.empty()) {
    s << " (";
    bool first = true;
    for (const auto& [type, n] : counts) {
      s << (first ? "" : ", ") << n << " " << type;
      first = false;
    }
    s << ")";
  }
  s << ", index sum " << topology.index_sum;
  return s.str();
}

std::string summaryLine(const DesignRun& run) {
  std::ostringstream s;
  const Domain& d = run.design.domain;
  switch (d.kind) {
    case Domain::Kind::Plane: s << "plane " << d.size.x() << " x " << d.size.y(); break;
    case Domain::Kind::Image: s << "image " << d.path; break;
    case Domain::Kind::Mesh: s << "mesh " << d.path; break;
  }
  const DomainSummary& m = run.report.domain;
  s << ": " << m.vertices << " vertices, " << m.faces << " faces, Euler characteristic "
    << m.euler_characteristic << ", " << m.boundary_loops
    << (m.boundary_loops == 1 ? " boundary loop" : " boundary loops") << "; "
    << run.design.elements.size() << (run.design.elements.size() == 1 ? " element" : " elements")
    << ", " << singularityCounts(run.report.topology) << ", "
    << run.report.topology.separatrices.size() << " separatrices";
  int failed = 0;
  for (const auto& e : run.report.edits) failed += e.ok ? 0 : 1;
  if (!run.report.edits.empty())
    s << "; " << run.report.edits.size() - failed << " of " << run.report.edits.size()
      << " edits applied";
  return s.str();
}

}  // namespace vfd::cli
